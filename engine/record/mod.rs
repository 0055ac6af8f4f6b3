//! record subsystem.
