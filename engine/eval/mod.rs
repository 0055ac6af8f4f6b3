//! eval subsystem.
