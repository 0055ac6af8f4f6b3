//! validate subsystem.
