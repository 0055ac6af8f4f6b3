use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::SystemTime;

use rhai::{AST, Engine};

use super::ScriptError;

/// One script file and its compiled AST; `mtime` drives hot reload.
#[derive(Debug, Clone)]
pub struct ScriptSource {
    pub path: PathBuf,
    pub display: String,
    pub ast: AST,
    pub mtime: Option<SystemTime>,
    pub sha256: String,
}

/// The named scripts of a run: `loop`, `planner`, and `prompts/<role>`.
#[derive(Debug, Clone, Default)]
pub struct ScriptSet {
    pub scripts: BTreeMap<String, ScriptSource>,
}

fn compile(engine: &Engine, path: &Path, display: &str) -> Result<ScriptSource, ScriptError> {
    let text = std::fs::read_to_string(path).map_err(|e| ScriptError {
        file: display.to_string(),
        line: None,
        col: None,
        message: format!("cannot read script: {e}"),
        code: Some("io".into()),
    })?;
    let mut ast = engine.compile(&text).map_err(|e| ScriptError::from_parse(display, &e))?;
    ast.set_source(display.to_string());
    let mtime = std::fs::metadata(path).and_then(|m| m.modified()).ok();
    Ok(ScriptSource {
        path: path.to_path_buf(),
        display: display.to_string(),
        ast,
        mtime,
        sha256: crate::record::sha256_hex(text.as_bytes()),
    })
}

impl ScriptSet {
    /// Compile `name -> path` pairs; `root` shortens paths in messages.
    pub fn load(engine: &Engine, root: &Path, entries: &[(&str, PathBuf)]) -> Result<Self, ScriptError> {
        let mut scripts = BTreeMap::new();
        for (name, path) in entries {
            let display = path.strip_prefix(root).unwrap_or(path).to_string_lossy().to_string();
            scripts.insert(name.to_string(), compile(engine, path, &display)?);
        }
        Ok(Self { scripts })
    }

    pub fn ast(&self, name: &str) -> Option<&AST> {
        self.scripts.get(name).map(|s| &s.ast)
    }

    pub fn display(&self, name: &str) -> String {
        self.scripts.get(name).map(|s| s.display.clone()).unwrap_or_else(|| name.to_string())
    }

    pub fn has_fn(&self, name: &str, fn_name: &str, params: usize) -> bool {
        self.ast(name)
            .map(|ast| ast.iter_functions().any(|f| f.name == fn_name && f.params.len() == params))
            .unwrap_or(false)
    }

    /// Recompile every script whose file changed. A script that fails to compile keeps
    /// its last good AST; the errors are returned for printing. Returns the reloaded names.
    pub fn reload_changed(&mut self, engine: &Engine) -> (Vec<String>, Vec<ScriptError>) {
        let mut reloaded = Vec::new();
        let mut errors = Vec::new();
        for (name, source) in self.scripts.iter_mut() {
            let mtime = std::fs::metadata(&source.path).and_then(|m| m.modified()).ok();
            if mtime.is_none() || mtime == source.mtime {
                continue;
            }
            match compile(engine, &source.path, &source.display) {
                Ok(fresh) => {
                    *source = fresh;
                    reloaded.push(name.clone());
                }
                Err(e) => {
                    // Remember the mtime so one bad save is reported once, not every decision.
                    source.mtime = mtime;
                    errors.push(e);
                }
            }
        }
        (reloaded, errors)
    }

    pub fn hashes(&self) -> BTreeMap<String, String> {
        self.scripts.values().map(|s| (s.display.clone(), s.sha256.clone())).collect()
    }
}
