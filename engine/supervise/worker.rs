//! One episode in a child process: started with the lifeline, waited for with a wall-clock
//! limit, and its end said in words (exit status, signal name, time limit). `eval` and a
//! supervised `run` both go through here.

use std::process::{Child, Command};
use std::time::{Duration, Instant};

use super::lifeline::DIE_WITH_PARENT_ENV;

/// How a worker ended.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Ending {
    /// It exited by itself with this status.
    Exited(i32),
    /// A signal ended it (a crash: SIGSEGV, SIGABRT, or a kill from outside).
    Signaled(i32),
    /// It was still running at the limit and was killed.
    TimedOut(Duration),
}

impl Ending {
    pub fn success(&self) -> bool {
        *self == Ending::Exited(0)
    }

    /// `exit status 3`, `killed by signal SIGSEGV`, `exceeded the time limit of 5 s and was
    /// killed`.
    pub fn describe(&self) -> String {
        match self {
            Ending::Exited(code) => format!("exit status {code}"),
            Ending::Signaled(sig) => format!("killed by signal {}", signal_name(*sig)),
            Ending::TimedOut(limit) => format!(
                "exceeded the time limit of {} s and was killed",
                limit.as_secs_f64()
            ),
        }
    }

    /// The shell's convention: the worker's own status, 128 + the signal, 124 for a time
    /// limit (as timeout(1)).
    pub fn exit_code(&self) -> u8 {
        match self {
            Ending::Exited(code) => u8::try_from(*code).unwrap_or(1).max(1),
            Ending::Signaled(sig) => u8::try_from(128 + sig).unwrap_or(255),
            Ending::TimedOut(_) => 124,
        }
    }
}

/// `SIGSEGV` for 11; the number for a signal this platform does not name.
pub fn signal_name(sig: i32) -> String {
    nix::sys::signal::Signal::try_from(sig)
        .map(|s| s.as_str().to_string())
        .unwrap_or_else(|_| format!("signal {sig}"))
}

/// Whether this process is a supervised worker: its parent (`eval`, or a supervised `run`)
/// bounds its time and records its death, so it runs its episode in-process.
pub fn is_worker() -> bool {
    std::env::var_os(DIE_WITH_PARENT_ENV).is_some()
}

/// Start `cmd` as a worker of this process: it dies with us (see `lifeline`) and knows it is
/// supervised (`is_worker`), so it does not supervise itself again.
pub fn spawn_worker(cmd: &mut Command) -> std::io::Result<Child> {
    cmd.env(DIE_WITH_PARENT_ENV, std::process::id().to_string())
        .spawn()
}

/// Wait for `child`, killing it at `limit`.
pub fn wait_with_limit(child: &mut Child, limit: Duration) -> std::io::Result<Ending> {
    let started = Instant::now();
    loop {
        if let Some(status) = child.try_wait()? {
            return Ok(ending_of(status));
        }
        if started.elapsed() >= limit {
            child.kill()?;
            child.wait()?;
            return Ok(Ending::TimedOut(limit));
        }
        std::thread::sleep(Duration::from_millis(50));
    }
}

fn ending_of(status: std::process::ExitStatus) -> Ending {
    use std::os::unix::process::ExitStatusExt;
    match (status.code(), status.signal()) {
        (Some(code), _) => Ending::Exited(code),
        (None, Some(sig)) => Ending::Signaled(sig),
        (None, None) => Ending::Exited(-1),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sh(script: &str) -> Command {
        let mut c = Command::new("/bin/sh");
        c.args(["-c", script]);
        c
    }

    #[test]
    fn endings_are_classified_and_described() {
        let mut child = spawn_worker(&mut sh("exit 3")).unwrap();
        let end = wait_with_limit(&mut child, Duration::from_secs(10)).unwrap();
        assert_eq!(end, Ending::Exited(3));
        assert_eq!(
            (end.describe().as_str(), end.exit_code()),
            ("exit status 3", 3)
        );

        let mut child = spawn_worker(&mut sh("kill -SEGV $$")).unwrap();
        let end = wait_with_limit(&mut child, Duration::from_secs(10)).unwrap();
        assert_eq!(end, Ending::Signaled(11));
        assert_eq!(end.describe(), "killed by signal SIGSEGV");
        assert_eq!(end.exit_code(), 139);

        let started = Instant::now();
        let mut child = spawn_worker(&mut sh("sleep 30")).unwrap();
        let end = wait_with_limit(&mut child, Duration::from_millis(300)).unwrap();
        assert!(started.elapsed() < Duration::from_secs(10));
        assert_eq!(
            end.describe(),
            "exceeded the time limit of 0.3 s and was killed"
        );
        assert_eq!(end.exit_code(), 124);
    }

    #[test]
    fn a_worker_is_told_it_is_supervised() {
        let mut child =
            spawn_worker(&mut sh(&format!("test -n \"${DIE_WITH_PARENT_ENV}\""))).unwrap();
        let end = wait_with_limit(&mut child, Duration::from_secs(10)).unwrap();
        assert!(end.success(), "{end:?}");
    }
}
