//! scenario subsystem.
