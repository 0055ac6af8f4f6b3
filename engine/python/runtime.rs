use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use pyo3::prelude::*;
use pyo3::types::PyList;

use super::py_error;
use crate::state::SensorError;

/// The project root: `HARNESSVLN_ROOT` if set, else the source tree the binary was built
/// from (so `target/debug/harnessvln` works from any working directory).
pub fn project_root() -> PathBuf {
    if let Ok(root) = std::env::var("HARNESSVLN_ROOT") {
        return PathBuf::from(root);
    }
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// `<root>/.venv/lib/python3.X/site-packages` for the interpreter we embed.
pub fn venv_site_packages(root: &Path, major: u8, minor: u8) -> PathBuf {
    root.join(".venv")
        .join("lib")
        .join(format!("python{major}.{minor}"))
        .join("site-packages")
}

static INIT: OnceLock<Result<(), SensorError>> = OnceLock::new();

/// Start the interpreter once and put `python_tools/` and the venv's site-packages first on
/// `sys.path` by absolute path. Safe to call many times.
pub fn ensure_initialized() -> Result<(), SensorError> {
    INIT.get_or_init(|| {
        Python::initialize();
        Python::attach(|py| setup_sys_path(py).map_err(|e| py_error(py, e)))
    })
    .clone()
}

fn setup_sys_path(py: Python<'_>) -> PyResult<()> {
    let root = project_root();
    let sys = py.import("sys")?;
    let version = sys.getattr("version_info")?;
    let major: u8 = version.getattr("major")?.extract()?;
    let minor: u8 = version.getattr("minor")?.extract()?;
    let path = sys.getattr("path")?.cast_into::<PyList>()?;
    let site = venv_site_packages(&root, major, minor);
    let tools = root.join("python_tools");
    // site-packages goes in through `site.addsitedir` so .pth files are honoured.
    py.import("site")?
        .call_method1("addsitedir", (site.to_string_lossy().to_string(),))?;
    let site_str = site.to_string_lossy().to_string();
    // addsitedir appends; move venv entries to the front so they win over pyenv's.
    let entries: Vec<String> = path.extract()?;
    let (venv, rest): (Vec<String>, Vec<String>) =
        entries.into_iter().partition(|p| p.starts_with(&site_str));
    let mut ordered = vec![tools.to_string_lossy().to_string()];
    ordered.extend(venv);
    ordered.extend(rest);
    ordered.dedup();
    sys.setattr("path", PyList::new(py, ordered)?)?;
    import_pybullet_quietly(py);
    Ok(())
}

/// pybullet's C module prints a build banner when it is imported (to stdout or stderr,
/// depending on the build), which would land in a command's JSON or in every run's log. The
/// import runs with file descriptors 1 and 2 on a temporary file; afterwards whatever was
/// printed, minus the banner, is written to stderr, so nothing else is lost and nothing
/// reaches stdout. Outside this window the descriptors are untouched.
const QUIET_PYBULLET: &std::ffi::CStr = cr#"
def _harnessvln_import_pybullet_quietly():
    import ctypes, importlib.util, os, sys, tempfile
    if importlib.util.find_spec("pybullet") is None:
        return
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except Exception:
            pass
    saved = (os.dup(1), os.dup(2))
    with tempfile.TemporaryFile() as captured:
        try:
            os.dup2(captured.fileno(), 1)
            os.dup2(captured.fileno(), 2)
            try:
                import pybullet  # noqa: F401
            except Exception:
                pass  # the world import reports it with a traceback
            finally:
                try:
                    ctypes.CDLL(None).fflush(None)  # C stdio buffers, before fd 1 returns
                except Exception:
                    pass
        finally:
            os.dup2(saved[0], 1)
            os.dup2(saved[1], 2)
            os.close(saved[0])
            os.close(saved[1])
        captured.seek(0)
        kept = [
            line
            for line in captured.read().splitlines(keepends=True)
            if not line.startswith(b"pybullet build time:")
        ]
        if kept:
            os.write(2, b"".join(kept))

_harnessvln_import_pybullet_quietly()
del _harnessvln_import_pybullet_quietly
"#;

fn import_pybullet_quietly(py: Python<'_>) {
    use std::io::Write;
    // Bytes Rust still buffers must leave before fd 1 and 2 are moved.
    let _ = std::io::stdout().flush();
    let _ = std::io::stderr().flush();
    // A failure here is only a banner left in place; a missing pybullet is reported by the
    // import that needs it (and by `doctor`).
    let _ = py.run(QUIET_PYBULLET, None, None);
}

/// What `harnessvln doctor` reports.
#[derive(Debug, Clone, serde::Serialize)]
pub struct PythonInfo {
    pub executable: String,
    pub version: String,
    pub build_interpreter: String,
    pub sys_path: Vec<String>,
    /// (package, version or the import error)
    pub packages: Vec<(String, Result<String, PackageError>)>,
}

/// Why a package's version is unknown: importing it, or asking its distribution, raised.
#[derive(Debug, Clone, serde::Serialize, thiserror::Error)]
#[serde(transparent)]
#[error("{message}")]
pub struct PackageError {
    /// The Python exception, as `ExceptionType: message`.
    pub message: String,
}

impl From<PyErr> for PackageError {
    fn from(e: PyErr) -> Self {
        PackageError {
            message: e.to_string(),
        }
    }
}

pub fn python_info() -> Result<PythonInfo, SensorError> {
    ensure_initialized()?;
    Python::attach(|py| {
        let inner = || -> PyResult<PythonInfo> {
            let sys = py.import("sys")?;
            let mut packages = Vec::new();
            for (name, module) in [
                ("numpy", "numpy"),
                ("pybullet", "pybullet"),
                ("opencv", "cv2"),
                ("trimesh", "trimesh"),
            ] {
                let version = py
                    .import(module)
                    .and_then(|m| version_of(py, module, &m))
                    .map_err(PackageError::from);
                packages.push((name.to_string(), version));
            }
            Ok(PythonInfo {
                executable: sys.getattr("executable")?.extract()?,
                version: sys.getattr("version")?.extract()?,
                build_interpreter: option_env!("HARNESSVLN_PYTHON_EXE")
                    .unwrap_or("?")
                    .to_string(),
                sys_path: sys.getattr("path")?.extract()?,
                packages,
            })
        };
        inner().map_err(|e| py_error(py, e))
    })
}

fn version_of(py: Python<'_>, module: &str, m: &Bound<'_, PyModule>) -> PyResult<String> {
    if let Ok(v) = m.getattr("__version__").and_then(|v| v.extract::<String>()) {
        return Ok(v);
    }
    // pybullet has no __version__; ask the installed distribution.
    py.import("importlib.metadata")
        .and_then(|md| md.call_method1("version", (module,)))
        .and_then(|v| v.extract::<String>())
}

/// Fault injection: raise a real exception inside the interpreter (python_tools/faults.py)
/// so the failure path sees a genuine traceback.
pub fn raise_injected_fault(tool: &str) -> Result<(), SensorError> {
    ensure_initialized()?;
    Python::attach(|py| {
        py.import("faults")
            .and_then(|m| m.call_method1("raise_injected", (tool,)))
            .map(|_| ())
            .map_err(|e| py_error(py, e))
    })
}

/// Whether this process has started an interpreter (asking does not start one), so a test
/// can prove it ran on Rust sensors alone.
pub fn interpreter_started() -> bool {
    Python::try_attach(|_| ()).is_some()
}
