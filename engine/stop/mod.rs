//! stop subsystem.
