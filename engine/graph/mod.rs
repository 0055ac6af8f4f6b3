//! graph subsystem.
