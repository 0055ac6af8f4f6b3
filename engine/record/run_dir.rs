use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU32, Ordering};
use std::time::{SystemTime, UNIX_EPOCH};

use sha2::{Digest, Sha256};

pub fn sha256_hex(bytes: &[u8]) -> String {
    let digest = Sha256::digest(bytes);
    digest.iter().map(|b| format!("{b:02x}")).collect()
}

/// `git rev-parse HEAD` of the project, `unknown` outside a checkout. A dirty tree is
/// marked so a table is never attributed to a clean revision it did not come from.
pub fn git_revision(root: &Path) -> String {
    let rev = std::process::Command::new("git")
        .arg("-C")
        .arg(root)
        .args(["rev-parse", "--short=12", "HEAD"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string());
    let Some(rev) = rev else {
        return "unknown".into();
    };
    let dirty = std::process::Command::new("git")
        .arg("-C")
        .arg(root)
        .args(["status", "--porcelain", "--untracked-files=no"])
        .output()
        .map(|o| !o.stdout.is_empty())
        .unwrap_or(false);
    if dirty { format!("{rev}-dirty") } else { rev }
}

/// Why a folder cannot become a run folder.
#[derive(Debug, thiserror::Error)]
pub enum RunDirError {
    #[error(
        "{path} is not empty and is not a run folder (it has no {RUN_FILE} or {METRICS_FILE}); nothing was written, choose another --out"
    )]
    NotARunFolder { path: String },
    #[error("{path} already holds a run; pass --force to replace it, or choose another --out")]
    ExistingRun { path: String },
    #[error("run folder {path}: {source}")]
    Io {
        path: String,
        source: std::io::Error,
    },
}

fn io_error(path: &Path) -> impl FnOnce(std::io::Error) -> RunDirError + '_ {
    move |source| RunDirError::Io {
        path: path.display().to_string(),
        source,
    }
}

/// The file every run writes first (provenance); its presence marks a run folder.
pub const RUN_FILE: &str = "run.json";
/// The agent's own occupancy map at the end of the run (one pixel per cell) and where it
/// sits in the world (written by the episode, drawn by the viewer).
pub const MAP_IMAGE: &str = "map.png";
pub const MAP_FILE: &str = "map.json";
/// Most floors a run folder's map.json lists (the viewer reads no more).
pub const MAX_FLOOR_MAPS: usize = 16;

/// The image of floor `number`'s map in a run folder that walked several floors.
pub fn floor_map_image(number: usize) -> String {
    format!("map-floor-{number}.png")
}
/// The file a finished (or crashed, see `supervise`) run leaves.
pub const METRICS_FILE: &str = "metrics.json";

/// Whether `dir` holds a run (ours or a crashed one): what `--force` may replace.
pub fn is_run_folder(dir: &Path) -> bool {
    dir.join(RUN_FILE).is_file() || dir.join(METRICS_FILE).is_file()
}

/// Whether `claim` made the folder or took an existing one (empty or cleared).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Claimed {
    Created,
    Existing,
}

/// Per-process sequence so ids minted in one process within one second differ.
static RUN_SEQ: AtomicU32 = AtomicU32::new(0);

/// `<yyyymmdd-hhmmss>-<name>-<pid>[-<n>]`: time for sorting, the pid and a per-process
/// counter for uniqueness; `create_unique` makes it unique for certain.
fn run_id(name: &str, seq: u32) -> String {
    let secs = SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map(|d| d.as_secs())
        .unwrap_or(0);
    let (days, rem) = (secs / 86_400, secs % 86_400);
    let (y, m, d) = civil_from_days(days as i64);
    // Safe and bounded (names that are not get a hash suffix, so they stay distinct).
    let safe = super::names::file_name_part(name);
    let mut id = format!(
        "{y:04}{m:02}{d:02}-{:02}{:02}{:02}-{safe}-{}",
        rem / 3600,
        (rem / 60) % 60,
        rem % 60,
        std::process::id()
    );
    if seq > 0 {
        id.push_str(&format!("-{seq}"));
    }
    id
}

// Howard Hinnant's days-to-civil; avoids a date crate for one timestamp.
fn civil_from_days(z: i64) -> (i64, u32, u32) {
    let z = z + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = (doy - (153 * mp + 2) / 5 + 1) as u32;
    let m = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
    let y = yoe + era * 400 + i64::from(m <= 2);
    (y, m, d)
}

/// A run folder and its well-known files.
#[derive(Debug, Clone)]
pub struct RunDir {
    pub root: PathBuf,
}

impl RunDir {
    /// A new folder `<parent>/<run-id>` that no other run (in this process or another one
    /// started the same second) has: `create_dir` is atomic, so of two racing creators one
    /// gets `AlreadyExists` and takes the next id.
    pub fn create_unique(parent: &Path, name: &str) -> Result<Self, RunDirError> {
        std::fs::create_dir_all(parent).map_err(io_error(parent))?;
        loop {
            let root = parent.join(run_id(name, RUN_SEQ.fetch_add(1, Ordering::Relaxed)));
            match std::fs::create_dir(&root) {
                Ok(()) => return Ok(Self { root }),
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
                Err(e) => return Err(io_error(&root)(e)),
            }
        }
    }

    /// Take `root` (`--out`) for a new run without clobbering anything: a missing folder is
    /// created, an empty one used; a run folder is cleared only with `force`; any other
    /// non-empty folder is refused (even with `force`) and left as it was.
    pub fn claim(root: &Path, force: bool) -> Result<(Self, Claimed), RunDirError> {
        let this = Self {
            root: root.to_path_buf(),
        };
        if !root.exists() {
            if let Some(parent) = root.parent().filter(|p| !p.as_os_str().is_empty()) {
                std::fs::create_dir_all(parent).map_err(io_error(parent))?;
            }
            return match std::fs::create_dir(root) {
                Ok(()) => Ok((this, Claimed::Created)),
                // Someone made it between our look and our create: judge it as it is now.
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => Self::claim(root, force),
                Err(e) => Err(io_error(root)(e)),
            };
        }
        let mut entries = std::fs::read_dir(root).map_err(io_error(root))?;
        if entries.next().is_none() {
            return Ok((this, Claimed::Existing));
        }
        let path = root.display().to_string();
        if !is_run_folder(root) {
            return Err(RunDirError::NotARunFolder { path });
        }
        if !force {
            return Err(RunDirError::ExistingRun { path });
        }
        // The folder itself stays (it may be a mount point or a link); its content goes.
        for entry in std::fs::read_dir(root).map_err(io_error(root))? {
            let entry = entry.map_err(io_error(root))?.path();
            let removed = if entry.is_dir() && !entry.is_symlink() {
                std::fs::remove_dir_all(&entry)
            } else {
                std::fs::remove_file(&entry)
            };
            removed.map_err(io_error(&entry))?;
        }
        Ok((this, Claimed::Existing))
    }

    pub fn file(&self, name: &str) -> PathBuf {
        self.root.join(name)
    }

    /// Write a whole file atomically (tmp + rename) so readers never see half a file.
    pub fn write_atomic(&self, name: &str, bytes: &[u8]) -> std::io::Result<()> {
        let target = self.file(name);
        if let Some(parent) = target.parent() {
            std::fs::create_dir_all(parent)?;
        }
        let tmp = target.with_extension("tmp");
        std::fs::write(&tmp, bytes)?;
        std::fs::rename(tmp, target)
    }

    pub fn write_json<T: serde::Serialize>(&self, name: &str, value: &T) -> std::io::Result<()> {
        let bytes = serde_json::to_vec_pretty(value).map_err(std::io::Error::other)?;
        self.write_atomic(name, &bytes)
    }

    /// Save an observation's RGB as JPEG under frames/.
    pub fn write_frame_jpeg(
        &self,
        id: &str,
        width: u32,
        height: u32,
        rgb: &[u8],
    ) -> std::io::Result<String> {
        let rel = format!("frames/{id}.jpg");
        let bytes =
            crate::jpeg::jpeg_bytes(rgb, width, height, 0).map_err(std::io::Error::other)?;
        self.write_atomic(&rel, &bytes)?;
        Ok(rel)
    }
}

/// Do `a` and `b` name one existing folder (after symlinks)? A run reading one folder and
/// writing another must not be pointed at the same one twice.
pub fn same_folder(a: &Path, b: &Path) -> bool {
    std::fs::canonicalize(a)
        .ok()
        .zip(std::fs::canonicalize(b).ok())
        .is_some_and(|(x, y)| x == y)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn civil_dates_match_known_days() {
        assert_eq!(civil_from_days(0), (1970, 1, 1));
        assert_eq!(civil_from_days(20_434), (2025, 12, 12));
    }

    fn scratch(tag: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("hvln-rundir-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn ids_minted_from_many_threads_at_once_are_all_distinct_folders() {
        let parent = scratch("unique");
        let made: Vec<PathBuf> = std::thread::scope(|s| {
            let handles: Vec<_> = (0..16)
                .map(|_| {
                    s.spawn(|| {
                        (0..8)
                            .map(|_| RunDir::create_unique(&parent, "same name").unwrap().root)
                            .collect::<Vec<_>>()
                    })
                })
                .collect();
            handles
                .into_iter()
                .flat_map(|h| h.join().unwrap())
                .collect()
        });
        let distinct: std::collections::BTreeSet<_> = made.iter().collect();
        assert_eq!(distinct.len(), 16 * 8);
        assert!(made.iter().all(|p| p.is_dir()));
        let name = made[0].file_name().unwrap().to_string_lossy().to_string();
        assert!(name.contains("-same-name-"), "{name}");
        let _ = std::fs::remove_dir_all(&parent);
    }

    #[test]
    fn a_long_name_is_cut_to_a_valid_file_name() {
        let parent = scratch("long");
        let dir = RunDir::create_unique(&parent, &"n".repeat(300)).unwrap();
        // The id is a timestamp, a counter and the cut name: well under the 255 of a file name.
        assert!(dir.root.file_name().unwrap().len() <= 128);
        let _ = std::fs::remove_dir_all(&parent);
    }

    #[test]
    fn claim_refuses_foreign_folders_and_clears_runs_only_when_forced() {
        let d = scratch("claim");
        let (_, how) = RunDir::claim(&d.join("new/run"), false).unwrap();
        assert_eq!(how, Claimed::Created);
        let (_, how) = RunDir::claim(&d.join("new/run"), false).unwrap();
        assert_eq!(how, Claimed::Existing, "an empty folder is taken as it is");

        let foreign = d.join("foreign");
        std::fs::create_dir_all(foreign.join("frames")).unwrap();
        std::fs::write(foreign.join("frames/keep.jpg"), b"x").unwrap();
        for force in [false, true] {
            let e = RunDir::claim(&foreign, force).unwrap_err();
            assert!(matches!(e, RunDirError::NotARunFolder { .. }), "{e}");
        }
        assert!(foreign.join("frames/keep.jpg").is_file());

        let run = d.join("run");
        std::fs::create_dir_all(run.join("frames")).unwrap();
        std::fs::write(run.join(RUN_FILE), b"{}").unwrap();
        let e = RunDir::claim(&run, false).unwrap_err();
        assert!(e.to_string().contains("--force"), "{e}");
        assert!(run.join(RUN_FILE).is_file());
        RunDir::claim(&run, true).unwrap();
        assert_eq!(std::fs::read_dir(&run).unwrap().count(), 0);
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn sha256_of_empty_input_is_the_standard_digest() {
        assert_eq!(
            sha256_hex(b""),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"
        );
    }
}
