//! script subsystem.
