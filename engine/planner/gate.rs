//! A limit on LLM requests shared by separate processes (the episode workers of one `eval
//! --jobs N`): at most `concurrency` requests in flight and at most `rpm` requests started in
//! any 60 s window, counted over every process given the same gate folder.
//!
//! Built on advisory file locks (`flock`), which the kernel releases when a process dies, so
//! a killed worker can never leak a slot:
//! - concurrency: files `slot-0.lock .. slot-{N-1}.lock`; a request holds an exclusive lock
//!   on one of them for as long as it is in flight;
//! - rate: `starts.log` holds the start times of recent requests; it is read, pruned and
//!   appended under an exclusive lock on `starts.lock`.

use std::fs::{File, OpenOptions};
use std::io::{Read, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};
use std::time::{Duration, SystemTime, UNIX_EPOCH};

/// How often a waiting request looks for a free slot again.
const POLL: Duration = Duration::from_millis(10);

#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct GateConfig {
    /// Folder shared by every process under the limit.
    pub dir: PathBuf,
    /// Requests in flight at once; None = unlimited.
    pub concurrency: Option<u32>,
    /// Requests started per minute; None = unlimited.
    pub rpm: Option<u32>,
}

#[derive(Debug, thiserror::Error)]
#[error("LLM request gate {path}: {cause}")]
pub struct GateError {
    pub path: PathBuf,
    pub cause: std::io::Error,
}

fn gate_err(path: &Path) -> impl FnOnce(std::io::Error) -> GateError + '_ {
    move |cause| GateError {
        path: path.to_path_buf(),
        cause,
    }
}

#[derive(Debug)]
pub struct RequestGate {
    config: GateConfig,
    window: Duration,
}

/// A request's place under the limit; dropping it frees the slot.
#[derive(Debug)]
pub struct GatePass {
    _slot: Option<File>,
    /// How long the request waited for its place.
    pub waited: Duration,
}

impl RequestGate {
    pub fn new(config: GateConfig) -> Result<Self, GateError> {
        Self::with_window(config, Duration::from_secs(60))
    }

    /// A gate whose rate window is `window` instead of a minute (for tests).
    pub fn with_window(config: GateConfig, window: Duration) -> Result<Self, GateError> {
        std::fs::create_dir_all(&config.dir).map_err(gate_err(&config.dir))?;
        Ok(Self { config, window })
    }

    pub fn config(&self) -> &GateConfig {
        &self.config
    }

    /// Blocks until the request may start: first a concurrency slot, then a place in the
    /// rate window (so a request waiting on the rate already holds its slot and is counted
    /// from the moment it really starts).
    pub fn acquire(&self) -> Result<GatePass, GateError> {
        let t0 = std::time::Instant::now();
        let slot = match self.config.concurrency {
            Some(n) => Some(self.slot(n.max(1))?),
            None => None,
        };
        if let Some(rpm) = self.config.rpm {
            self.rate(rpm.max(1))?;
        }
        Ok(GatePass {
            _slot: slot,
            waited: t0.elapsed(),
        })
    }

    fn slot(&self, n: u32) -> Result<File, GateError> {
        let files: Vec<(PathBuf, File)> = (0..n)
            .map(|i| {
                let path = self.config.dir.join(format!("slot-{i}.lock"));
                let f = OpenOptions::new()
                    .create(true)
                    .truncate(false)
                    .write(true)
                    .open(&path)
                    .map_err(gate_err(&path))?;
                Ok((path, f))
            })
            .collect::<Result<_, GateError>>()?;
        loop {
            for (path, f) in &files {
                match f.try_lock() {
                    Ok(()) => return f.try_clone().map_err(gate_err(path)),
                    Err(std::fs::TryLockError::WouldBlock) => {}
                    Err(std::fs::TryLockError::Error(e)) => return Err(gate_err(path)(e)),
                }
            }
            std::thread::sleep(POLL);
        }
    }

    fn rate(&self, rpm: u32) -> Result<(), GateError> {
        let lock_path = self.config.dir.join("starts.lock");
        let log_path = self.config.dir.join("starts.log");
        loop {
            let lock = OpenOptions::new()
                .create(true)
                .truncate(false)
                .write(true)
                .open(&lock_path)
                .map_err(gate_err(&lock_path))?;
            lock.lock().map_err(gate_err(&lock_path))?;
            let mut log = OpenOptions::new()
                .create(true)
                .truncate(false)
                .read(true)
                .write(true)
                .open(&log_path)
                .map_err(gate_err(&log_path))?;
            let mut text = String::new();
            log.read_to_string(&mut text).map_err(gate_err(&log_path))?;
            let now = now_ms();
            let window_ms = self.window.as_millis() as u64;
            let mut starts: Vec<u64> = text
                .split_whitespace()
                .filter_map(|s| s.parse().ok())
                .filter(|&t: &u64| t + window_ms > now)
                .collect();
            starts.sort_unstable();
            let wait_ms = if starts.len() < rpm as usize {
                starts.push(now);
                None
            } else {
                // The oldest start of the full window leaves it at `oldest + window`.
                Some((starts[starts.len() - rpm as usize] + window_ms).saturating_sub(now))
            };
            let body: String = starts.iter().map(|t| format!("{t}\n")).collect();
            log.seek(SeekFrom::Start(0))
                .and_then(|_| log.set_len(0))
                .and_then(|_| log.write_all(body.as_bytes()))
                .map_err(gate_err(&log_path))?;
            drop(lock);
            match wait_ms {
                None => return Ok(()),
                Some(ms) => std::thread::sleep(Duration::from_millis(ms.max(1))),
            }
        }
    }
}

fn now_ms() -> u64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map(|d| d.as_millis() as u64)
        .unwrap_or(0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Arc;
    use std::sync::atomic::{AtomicUsize, Ordering};

    fn dir(tag: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!(
            "hvln-gate-{tag}-{}-{}",
            std::process::id(),
            now_ms()
        ));
        let _ = std::fs::remove_dir_all(&d);
        d
    }

    #[test]
    fn one_slot_admits_one_holder_at_a_time() {
        let config = GateConfig {
            dir: dir("slot"),
            concurrency: Some(1),
            rpm: None,
        };
        let in_flight = Arc::new(AtomicUsize::new(0));
        let peak = Arc::new(AtomicUsize::new(0));
        let threads: Vec<_> = (0..4)
            .map(|_| {
                let (config, in_flight, peak) = (config.clone(), in_flight.clone(), peak.clone());
                std::thread::spawn(move || {
                    // A gate per thread, as in separate processes: only the files are shared.
                    let gate = RequestGate::new(config).expect("gate");
                    for _ in 0..3 {
                        let pass = gate.acquire().expect("pass");
                        let now = in_flight.fetch_add(1, Ordering::SeqCst) + 1;
                        peak.fetch_max(now, Ordering::SeqCst);
                        std::thread::sleep(Duration::from_millis(5));
                        in_flight.fetch_sub(1, Ordering::SeqCst);
                        drop(pass);
                    }
                })
            })
            .collect();
        for t in threads {
            t.join().expect("thread");
        }
        assert_eq!(peak.load(Ordering::SeqCst), 1);
    }

    #[test]
    fn the_rate_window_holds_back_the_request_over_the_limit() {
        let config = GateConfig {
            dir: dir("rate"),
            concurrency: None,
            rpm: Some(2),
        };
        let gate = RequestGate::with_window(config, Duration::from_millis(400)).expect("gate");
        let t0 = std::time::Instant::now();
        let a = gate.acquire().expect("1st");
        let b = gate.acquire().expect("2nd");
        assert!(a.waited < Duration::from_millis(200) && b.waited < Duration::from_millis(200));
        let c = gate.acquire().expect("3rd");
        assert!(
            t0.elapsed() >= Duration::from_millis(390),
            "{:?}",
            t0.elapsed()
        );
        assert!(c.waited >= Duration::from_millis(300), "{:?}", c.waited);
    }
}
