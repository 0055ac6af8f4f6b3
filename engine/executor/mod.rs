//! executor subsystem.
