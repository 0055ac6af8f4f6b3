//! Run and eval folders as untrusted input: `report`, `merge`, `compare` and `rescore` read
//! folders someone else may have made. Below the folder they are given, nothing is followed
//! out of it: a symlink (file or folder) is refused, so is anything but a regular file
//! (a FIFO would block the open, a device could be endless), and a file over its bound is
//! not read whole. Writes go to a fresh temp file in the same folder renamed over the
//! target: a rename replaces a symlink there instead of writing through it.

use std::fs::{File, Metadata, OpenOptions};
use std::io::{Read, Write};
use std::os::unix::fs::MetadataExt;
use std::path::{Component, Path, PathBuf};
use std::sync::atomic::{AtomicU32, Ordering};

/// Why a file of a folder was not read or written.
#[derive(Debug, thiserror::Error)]
pub enum UntrustedError {
    #[error("refused to follow a symlink ({path})")]
    Symlink { path: PathBuf },
    #[error("refused to open a {kind}, not a regular file ({path})")]
    NotRegular { kind: &'static str, path: PathBuf },
    #[error("refused a file of {size} bytes, over the bound of {limit} ({path})")]
    TooLarge {
        size: u64,
        limit: u64,
        path: PathBuf,
    },
    #[error("not a JPEG (no FF D8 FF signature) ({path})")]
    NotJpeg { path: PathBuf },
    #[error("not an {mime} file (its first bytes are not that signature) ({path})")]
    NotImage { mime: &'static str, path: PathBuf },
    #[error("refused a path outside the run folder: {rel:?} ({root})")]
    Outside { rel: String, root: PathBuf },
    #[error("cannot {action}: {cause} ({path})")]
    Io {
        action: &'static str,
        path: PathBuf,
        cause: std::io::Error,
    },
}

impl UntrustedError {
    /// Whether the file simply is not there (callers often treat that as "optional").
    pub fn is_not_found(&self) -> bool {
        matches!(self, UntrustedError::Io { cause, .. } if cause.kind() == std::io::ErrorKind::NotFound)
    }
}

fn io_err(action: &'static str, path: &Path) -> impl FnOnce(std::io::Error) -> UntrustedError {
    let path = path.to_path_buf();
    move |cause| UntrustedError::Io {
        action,
        path,
        cause,
    }
}

fn kind_of(m: &Metadata) -> &'static str {
    use std::os::unix::fs::FileTypeExt;
    let t = m.file_type();
    if t.is_dir() {
        "folder"
    } else if t.is_fifo() {
        "FIFO"
    } else if t.is_socket() {
        "socket"
    } else if t.is_char_device() {
        "character device"
    } else if t.is_block_device() {
        "block device"
    } else {
        "special file"
    }
}

/// `root/rel` when every part below `root` exists and none is a symlink; `rel` must be
/// relative without `..`. The last part is not checked for its type.
pub fn inside(root: &Path, rel: &str) -> Result<PathBuf, UntrustedError> {
    let outside = || UntrustedError::Outside {
        rel: rel.to_string(),
        root: root.to_path_buf(),
    };
    let p = Path::new(rel);
    if rel.is_empty()
        || !p
            .components()
            .all(|c| matches!(c, Component::Normal(_) | Component::CurDir))
    {
        return Err(outside());
    }
    let mut at = root.to_path_buf();
    for c in p.components() {
        if let Component::Normal(name) = c {
            at.push(name);
            let m = std::fs::symlink_metadata(&at).map_err(io_err("read", &at))?;
            if m.file_type().is_symlink() {
                return Err(UntrustedError::Symlink { path: at });
            }
        }
    }
    Ok(at)
}

/// Whether `path` is a folder itself (not a symlink to one).
pub fn is_real_dir(path: &Path) -> bool {
    std::fs::symlink_metadata(path).is_ok_and(|m| m.is_dir())
}

/// Whether `path` is a regular file itself (not a symlink, FIFO or device).
pub fn is_real_file(path: &Path) -> bool {
    std::fs::symlink_metadata(path).is_ok_and(|m| m.is_file())
}

/// The metadata of `path` if it is a regular file (not followed through a symlink) of at
/// most `limit` bytes.
pub fn check_regular(path: &Path, limit: u64) -> Result<Metadata, UntrustedError> {
    let m = std::fs::symlink_metadata(path).map_err(io_err("read", path))?;
    if m.file_type().is_symlink() {
        return Err(UntrustedError::Symlink {
            path: path.to_path_buf(),
        });
    }
    if !m.is_file() {
        return Err(UntrustedError::NotRegular {
            kind: kind_of(&m),
            path: path.to_path_buf(),
        });
    }
    if m.len() > limit {
        return Err(UntrustedError::TooLarge {
            size: m.len(),
            limit,
            path: path.to_path_buf(),
        });
    }
    Ok(m)
}

/// Open `path` for reading after [`check_regular`]; the opened file must be the one that
/// was checked (same device and inode), so a swap in between is refused too.
pub fn open_regular(path: &Path, limit: u64) -> Result<File, UntrustedError> {
    let before = check_regular(path, limit)?;
    open_checked(path, &before)
}

/// The open of a file `check_regular` passed as `before`. It never blocks and never follows
/// a symlink: a FIFO swapped in after the check would block a plain open until a writer
/// came (`O_NONBLOCK` returns at once), a symlink swapped in fails (`O_NOFOLLOW`), and
/// anything but the checked file is refused.
fn open_checked(path: &Path, before: &Metadata) -> Result<File, UntrustedError> {
    use std::os::unix::fs::OpenOptionsExt;
    let f = OpenOptions::new()
        .read(true)
        .custom_flags(nix::libc::O_NONBLOCK | nix::libc::O_NOFOLLOW)
        .open(path)
        .map_err(|cause| match cause.raw_os_error() {
            Some(nix::libc::ELOOP) => UntrustedError::Symlink {
                path: path.to_path_buf(),
            },
            _ => io_err("open", path)(cause),
        })?;
    let after = f.metadata().map_err(io_err("read", path))?;
    if after.dev() != before.dev() || after.ino() != before.ino() || !after.is_file() {
        return Err(UntrustedError::NotRegular {
            kind: "file replaced while opened",
            path: path.to_path_buf(),
        });
    }
    Ok(f)
}

/// The bytes of a regular file of at most `limit` bytes (never more are read, even if it
/// grows).
pub fn read_regular(path: &Path, limit: u64) -> Result<Vec<u8>, UntrustedError> {
    let f = open_regular(path, limit)?;
    let mut bytes = Vec::new();
    f.take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(io_err("read", path))?;
    if bytes.len() as u64 > limit {
        return Err(UntrustedError::TooLarge {
            size: bytes.len() as u64,
            limit,
            path: path.to_path_buf(),
        });
    }
    Ok(bytes)
}

/// A record file (JSON, JSONL) under [`crate::limits::RECORD_FILE_BYTES`], as text (lossy:
/// a crash mid-write can cut a multi-byte character).
pub fn read_record_text(path: &Path) -> Result<String, UntrustedError> {
    let bytes = read_regular(path, crate::limits::RECORD_FILE_BYTES)?;
    Ok(match String::from_utf8(bytes) {
        Ok(s) => s,
        Err(e) => String::from_utf8_lossy(e.as_bytes()).into_owned(),
    })
}

/// Like [`read_record_text`], `None` when the file is not there.
pub fn read_record_text_opt(path: &Path) -> Result<Option<String>, UntrustedError> {
    match read_record_text(path) {
        Ok(t) => Ok(Some(t)),
        Err(e) if e.is_not_found() => Ok(None),
        Err(e) => Err(e),
    }
}

/// A JPEG frame `root/rel`: inside the folder, a regular file under
/// [`crate::limits::REPORT_FRAME_BYTES`], starting with the JPEG signature.
pub fn read_jpeg(root: &Path, rel: &str) -> Result<Vec<u8>, UntrustedError> {
    let path = inside(root, rel)?;
    let bytes = read_regular(&path, crate::limits::REPORT_FRAME_BYTES)?;
    if !bytes.starts_with(&[0xFF, 0xD8, 0xFF]) {
        return Err(UntrustedError::NotJpeg { path });
    }
    Ok(bytes)
}

/// An image file `root/rel` for a page: inside the folder, a regular file under
/// [`crate::limits::REPORT_FRAME_BYTES`], whose first bytes are the signature its extension
/// names (`.jpg`/`.jpeg` JPEG, `.png` PNG, `.gif` GIF). Returns the bytes and MIME type.
pub fn read_image(root: &Path, rel: &str) -> Result<(Vec<u8>, &'static str), UntrustedError> {
    let ext = Path::new(rel)
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let (mime, magic): (&'static str, &[u8]) = match ext.as_deref() {
        Some("png") => ("image/png", b"\x89PNG"),
        Some("gif") => ("image/gif", b"GIF8"),
        _ => return read_jpeg(root, rel).map(|b| (b, "image/jpeg")),
    };
    let path = inside(root, rel)?;
    let bytes = read_regular(&path, crate::limits::REPORT_FRAME_BYTES)?;
    if !bytes.starts_with(magic) {
        return Err(UntrustedError::NotImage { mime, path });
    }
    Ok((bytes, mime))
}

static TMP_SEQ: AtomicU32 = AtomicU32::new(0);

/// Write `path` whole: a new temp file beside it (created exclusively, so a planted file or
/// symlink of that name is never written through), then renamed over `path`. A symlink at
/// `path` is replaced, not followed; readers never see half a file.
pub fn write_replacing(path: &Path, bytes: &[u8]) -> Result<(), UntrustedError> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    loop {
        let tmp = dir.join(format!(
            ".{name}.{}-{}.tmp",
            std::process::id(),
            TMP_SEQ.fetch_add(1, Ordering::Relaxed)
        ));
        let mut f = match OpenOptions::new().write(true).create_new(true).open(&tmp) {
            Ok(f) => f,
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
            Err(e) => return Err(io_err("write", &tmp)(e)),
        };
        let written = f.write_all(bytes).and_then(|()| f.sync_data());
        drop(f);
        if let Err(e) = written.map_err(io_err("write", &tmp)) {
            let _ = std::fs::remove_file(&tmp);
            return Err(e);
        }
        return std::fs::rename(&tmp, path).map_err(|cause| {
            let _ = std::fs::remove_file(&tmp);
            io_err("write", path)(cause)
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(tag: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("hvln-untrusted-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn a_write_replaces_a_symlink_instead_of_writing_through_it() {
        let d = scratch("write");
        let victim = d.join("victim.txt");
        std::fs::write(&victim, b"keep").unwrap();
        std::fs::create_dir(d.join("run")).unwrap();
        std::os::unix::fs::symlink(&victim, d.join("run/viewer.html")).unwrap();
        write_replacing(&d.join("run/viewer.html"), b"<html>").unwrap();
        assert_eq!(std::fs::read(&victim).unwrap(), b"keep");
        assert!(is_real_file(&d.join("run/viewer.html")));
        assert_eq!(std::fs::read(d.join("run/viewer.html")).unwrap(), b"<html>");
        assert_eq!(
            std::fs::read_dir(d.join("run")).unwrap().count(),
            1,
            "no temp left"
        );
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn reads_refuse_symlinks_fifos_big_files_and_non_jpegs() {
        let d = scratch("read");
        std::fs::create_dir(d.join("frames")).unwrap();
        std::os::unix::fs::symlink("/etc/passwd", d.join("frames/a.jpg")).unwrap();
        assert!(matches!(
            read_jpeg(&d, "frames/a.jpg"),
            Err(UntrustedError::Symlink { .. })
        ));
        nix_mkfifo(&d.join("frames/b.jpg"));
        assert!(matches!(
            read_jpeg(&d, "frames/b.jpg"),
            Err(UntrustedError::NotRegular { kind: "FIFO", .. })
        ));
        let big = File::create(d.join("frames/c.jpg")).unwrap();
        big.set_len(3 * 1024 * 1024 * 1024).unwrap();
        assert!(matches!(
            read_jpeg(&d, "frames/c.jpg"),
            Err(UntrustedError::TooLarge { .. })
        ));
        std::fs::write(d.join("frames/d.jpg"), b"root:x:0:0").unwrap();
        assert!(matches!(
            read_jpeg(&d, "frames/d.jpg"),
            Err(UntrustedError::NotJpeg { .. })
        ));
        std::fs::write(d.join("frames/e.jpg"), [0xFF, 0xD8, 0xFF, 0xE0]).unwrap();
        assert!(read_jpeg(&d, "frames/e.jpg").is_ok());
        assert!(matches!(
            read_jpeg(&d, "../x.jpg"),
            Err(UntrustedError::Outside { .. })
        ));
        std::os::unix::fs::symlink(d.join("frames"), d.join("linked")).unwrap();
        assert!(matches!(
            read_jpeg(&d, "linked/e.jpg"),
            Err(UntrustedError::Symlink { .. })
        ));
        let _ = std::fs::remove_dir_all(&d);
    }

    /// A FIFO (or a symlink) swapped in between the type check and the open: the open
    /// returns at once and the swap is refused, with no writer ever coming.
    #[test]
    fn a_fifo_swapped_in_after_the_check_does_not_block_the_open() {
        let d = scratch("swap");
        let path = d.join("metrics.json");
        std::fs::write(&path, b"{}").unwrap();
        let checked = check_regular(&path, 1024).unwrap();
        std::fs::remove_file(&path).unwrap();
        nix_mkfifo(&path);
        let (tx, rx) = std::sync::mpsc::channel();
        let p = path.clone();
        let c = checked.clone();
        std::thread::spawn(move || {
            let _ = tx.send(open_checked(&p, &c).map(|_| ()));
        });
        let opened = rx
            .recv_timeout(std::time::Duration::from_secs(5))
            .expect("the open of a swapped-in FIFO blocked");
        assert!(
            matches!(
                opened,
                Err(UntrustedError::NotRegular {
                    kind: "file replaced while opened",
                    ..
                })
            ),
            "{opened:?}"
        );
        std::fs::remove_file(&path).unwrap();
        std::fs::write(d.join("elsewhere.json"), b"{}").unwrap();
        std::os::unix::fs::symlink(d.join("elsewhere.json"), &path).unwrap();
        assert!(matches!(
            open_checked(&path, &checked),
            Err(UntrustedError::Symlink { .. })
        ));
        let _ = std::fs::remove_dir_all(&d);
    }

    fn nix_mkfifo(path: &Path) {
        let ok = std::process::Command::new("mkfifo")
            .arg(path)
            .status()
            .unwrap()
            .success();
        assert!(ok);
    }
}
