//! tools subsystem.
