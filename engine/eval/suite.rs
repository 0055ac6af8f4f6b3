//! A suite: the sorted list of episodes an evaluation runs. SUITE is a folder of scenario
//! files (or a folder holding `suite.yaml`) or a suite file listing them. Sorting by episode
//! id makes `--shard i/N` slices deterministic across machines.

use std::path::{Path, PathBuf};

use serde_yaml::Value;
use sha2::{Digest, Sha256};

use super::error::{EvalError, Result, io};
use crate::bench::SUITE_FILE;

#[derive(Debug, Clone, PartialEq)]
pub struct SuiteEntry {
    /// Episode id: the scenario's `name`, else the file stem.
    pub id: String,
    pub path: PathBuf,
    /// Task family for tables: the suite's `family`, else the scenario's `task.kind`.
    pub family: String,
    pub task_kind: String,
    pub sha256: String,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Suite {
    pub source: PathBuf,
    pub entries: Vec<SuiteEntry>,
}

/// `i/N`: this process runs the episodes whose sorted index is congruent to i mod N.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

impl Shard {
    pub fn parse(text: &str) -> Result<Shard> {
        let bad = || EvalError::Shard(text.to_string());
        let (i, n) = text.split_once('/').ok_or_else(bad)?;
        let index: usize = i.trim().parse().map_err(|_| bad())?;
        let count: usize = n.trim().parse().map_err(|_| bad())?;
        if count == 0 || index >= count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }
}

impl Suite {
    pub fn load(path: &Path) -> Result<Suite> {
        let meta = std::fs::metadata(path).map_err(io("read suite", path))?;
        let mut entries = if meta.is_dir() {
            let listed = path.join(SUITE_FILE);
            if listed.is_file() {
                from_suite_file(&listed)?
            } else {
                from_folder(path)?
            }
        } else {
            from_suite_file(path)?
        };
        entries.sort_by(|a, b| a.id.cmp(&b.id));
        for w in entries.windows(2) {
            if w[0].id == w[1].id {
                return Err(EvalError::Suite {
                    path: path.to_path_buf(),
                    detail: format!(
                        "episode id '{}' appears twice ({} and {})",
                        w[0].id,
                        w[0].path.display(),
                        w[1].path.display()
                    ),
                });
            }
        }
        if entries.is_empty() {
            return Err(EvalError::Suite {
                path: path.to_path_buf(),
                detail: "no scenario files".into(),
            });
        }
        Ok(Suite {
            source: path.to_path_buf(),
            entries,
        })
    }

    /// This shard's slice, in suite order.
    pub fn shard(&self, shard: Option<Shard>) -> Vec<SuiteEntry> {
        match shard {
            None => self.entries.clone(),
            Some(s) => self
                .entries
                .iter()
                .enumerate()
                .filter(|(i, _)| i % s.count == s.index)
                .map(|(_, e)| e.clone())
                .collect(),
        }
    }
}

pub fn sha256_hex(bytes: &[u8]) -> String {
    let digest = Sha256::digest(bytes);
    digest.iter().map(|b| format!("{b:02x}")).collect()
}

fn entry(path: &Path, family: Option<String>, id: Option<String>) -> Result<SuiteEntry> {
    let bytes = std::fs::read(path).map_err(io("read scenario", path))?;
    let doc: Value = serde_yaml::from_slice(&bytes).map_err(|cause| EvalError::Yaml {
        path: path.to_path_buf(),
        cause,
    })?;
    let name = doc
        .get("name")
        .and_then(Value::as_str)
        .filter(|s| !s.is_empty())
        .map(str::to_string);
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let id = id.or(name).unwrap_or(stem);
    if id.is_empty() || id.contains(['/', '\\']) || id.starts_with('.') {
        return Err(EvalError::Suite {
            path: path.to_path_buf(),
            detail: format!("episode id '{id}' cannot name a folder"),
        });
    }
    let task_kind = doc
        .get("task")
        .and_then(|t| t.get("kind"))
        .and_then(Value::as_str)
        .unwrap_or("unknown")
        .to_string();
    Ok(SuiteEntry {
        id,
        path: path.to_path_buf(),
        family: family.unwrap_or_else(|| task_kind.clone()),
        task_kind,
        sha256: sha256_hex(&bytes),
    })
}

fn is_scenario(path: &Path) -> bool {
    matches!(
        path.extension().and_then(|e| e.to_str()),
        Some("yaml" | "yml")
    ) && path.file_name().is_some_and(|n| n != SUITE_FILE)
}

fn from_folder(dir: &Path) -> Result<Vec<SuiteEntry>> {
    let mut files = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for item in std::fs::read_dir(&d).map_err(io("list suite folder", &d))? {
            let p = item.map_err(io("list suite folder", &d))?.path();
            if p.is_dir() {
                stack.push(p);
            } else if is_scenario(&p) {
                files.push(p);
            }
        }
    }
    files.sort();
    files.iter().map(|p| entry(p, None, None)).collect()
}

/// `episodes:` is a list of file paths (relative to the suite file) or of
/// `{file, id?, family?}` mappings.
fn from_suite_file(path: &Path) -> Result<Vec<SuiteEntry>> {
    let text = std::fs::read_to_string(path).map_err(io("read suite", path))?;
    let doc: Value = serde_yaml::from_str(&text).map_err(|cause| EvalError::Yaml {
        path: path.to_path_buf(),
        cause,
    })?;
    let bad = |detail: String| EvalError::Suite {
        path: path.to_path_buf(),
        detail,
    };
    let list = doc
        .get("episodes")
        .and_then(Value::as_sequence)
        .ok_or_else(|| bad("expected `episodes:` with a list of scenario files".into()))?;
    let base = path.parent().unwrap_or(Path::new("."));
    list.iter()
        .enumerate()
        .map(|(i, item)| {
            let (file, id, family) = match item {
                Value::String(s) => (s.clone(), None, None),
                Value::Mapping(_) => {
                    let file = item
                        .get("file")
                        .and_then(Value::as_str)
                        .ok_or_else(|| bad(format!("episodes[{i}]: missing `file`")))?;
                    let s = |k: &str| item.get(k).and_then(Value::as_str).map(str::to_string);
                    (file.to_string(), s("id"), s("family"))
                }
                _ => {
                    return Err(bad(format!(
                        "episodes[{i}]: expected a path or a mapping with `file`"
                    )));
                }
            };
            entry(&base.join(file), family, id)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shard_parse() {
        assert_eq!(Shard::parse("1/4").unwrap(), Shard { index: 1, count: 4 });
        for bad in ["4/4", "1", "a/2", "0/0", "-1/3"] {
            assert!(Shard::parse(bad).is_err(), "{bad}");
        }
    }
}
