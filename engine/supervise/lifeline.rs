//! A worker process that dies with the evaluation that started it.
//!
//! `eval` and a supervised `run` set `HARNESSVLN_DIE_WITH_PARENT=<its pid>` for each worker
//! they spawn (`spawn_worker`); the variable also tells the worker it is supervised. The worker
//! asks the kernel for SIGKILL when that parent goes, so a killed evaluation leaves
//! no runners burning CPU (their unfinished folders are cleaned by `--resume`).

/// Environment variable naming the parent a worker must not outlive.
pub const DIE_WITH_PARENT_ENV: &str = "HARNESSVLN_DIE_WITH_PARENT";

/// Arm the death signal if asked. `Err` means the parent is already gone (it died between
/// spawning us and this call), so the caller should stop at once.
pub fn arm_from_env() -> Result<(), String> {
    let Ok(value) = std::env::var(DIE_WITH_PARENT_ENV) else {
        return Ok(());
    };
    let Ok(parent) = value.trim().parse::<i32>() else {
        return Err(format!(
            "{DIE_WITH_PARENT_ENV}={value:?} is not a process id"
        ));
    };
    arm(parent)
}

#[cfg(target_os = "linux")]
fn arm(parent: i32) -> Result<(), String> {
    use nix::sys::prctl::set_pdeathsig;
    use nix::sys::signal::Signal;
    set_pdeathsig(Signal::SIGKILL).map_err(|e| format!("prctl(PR_SET_PDEATHSIG): {e}"))?;
    if nix::unistd::getppid().as_raw() != parent {
        return Err(format!("the parent process {parent} is already gone"));
    }
    Ok(())
}

#[cfg(not(target_os = "linux"))]
fn arm(_parent: i32) -> Result<(), String> {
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
        assert!(arm(ours + 1_000_000).unwrap_err().contains("already gone"));
    }
}
