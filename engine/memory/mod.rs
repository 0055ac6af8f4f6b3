//! memory subsystem.
