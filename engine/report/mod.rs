//! report subsystem.
