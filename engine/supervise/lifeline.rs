//! A worker process that dies with the evaluation that started it.
//!
//! `eval` and a supervised `run` set `HARNESSVLN_DIE_WITH_PARENT=<its pid>` for each worker
//! they spawn (`spawn_worker`); the variable also tells the worker it is supervised. The worker
//! asks the kernel for SIGKILL when that parent goes, so a killed evaluation leaves
//! no runners burning CPU (their unfinished folders are cleaned by `--resume`).

/// Environment variable naming the parent a worker must not outlive.
pub const DIE_WITH_PARENT_ENV: &str = "HARNESSVLN_DIE_WITH_PARENT";

/// Why a worker could not tie itself to its parent.
#[derive(Debug, thiserror::Error)]
pub enum LifelineError {
    #[error("{env}={0:?} is not a process id", env = DIE_WITH_PARENT_ENV)]
    NotAPid(String),
    #[error("prctl(PR_SET_PDEATHSIG): {0}")]
    DeathSignal(nix::Error),
    #[error("the parent process {0} is already gone")]
    ParentGone(i32),
}

/// Arm the death signal if asked. `Err` means the parent is already gone (it died between
/// spawning us and this call), so the caller should stop at once.
pub fn arm_from_env() -> Result<(), LifelineError> {
    let Ok(value) = std::env::var(DIE_WITH_PARENT_ENV) else {
        return Ok(());
    };
    let Ok(parent) = value.trim().parse::<i32>() else {
        return Err(LifelineError::NotAPid(value));
    };
    arm(parent)
}

#[cfg(target_os = "linux")]
fn arm(parent: i32) -> Result<(), LifelineError> {
    use nix::sys::prctl::set_pdeathsig;
    use nix::sys::signal::Signal;
    set_pdeathsig(Signal::SIGKILL).map_err(LifelineError::DeathSignal)?;
    if nix::unistd::getppid().as_raw() != parent {
        return Err(LifelineError::ParentGone(parent));
    }
    Ok(())
}

#[cfg(not(target_os = "linux"))]
fn arm(_parent: i32) -> Result<(), LifelineError> {
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_wrong_parent_is_refused() {
        // Our real parent is the test harness, never pid 1 of a container's init here.
        let ours = nix::unistd::getppid().as_raw();
        assert!(arm(ours).is_ok());
        let err = arm(ours + 1_000_000).unwrap_err();
        assert!(matches!(err, LifelineError::ParentGone(_)), "{err}");
        assert!(err.to_string().contains("already gone"), "{err}");
    }
}
