//! geometry subsystem.
