//! planner subsystem.
