//! The documentation as something that can be wrong: the README is a front door of at most
//! 250 lines that shows the test command and links every page under docs/; every relative
//! link in the project's Markdown reaches a file inside the repository (and an `#anchor` a
//! heading of it); the README's folder list is a true layering of the engine's real
//! `crate::` imports; code cites the design document in the repository by a section it has,
//! and the design page's scenario example loads.

mod design;
mod layers;
mod links;
mod markdown;

use std::path::{Path, PathBuf};

/// The longest the README may be: a front door, not a log (results live in docs/results.md).
const README_MAX_LINES: usize = 250;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("read {}: {e}", path.display()))
}

/// The folders of the project's own files (not data, suites or runs a user keeps beside them).
const PROJECT_DIRS: [&str; 9] = [
    "docs",
    "engine",
    "scripts",
    "python_tools",
    "scenarios",
    "tests",
    "examples",
    "benches",
    ".ci",
];

/// The project's files whose name ends with `suffix`: those at the top level and those under
/// its own folders.
fn project_files(suffix: &str) -> Vec<PathBuf> {
    let root = root();
    let mut out: Vec<PathBuf> = std::fs::read_dir(&root)
        .expect("the project folder")
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.is_file() && p.to_string_lossy().ends_with(suffix))
        .collect();
    for dir in PROJECT_DIRS {
        out.extend(files_under(&root.join(dir), suffix));
    }
    out.sort();
    out
}

/// Files under `dir` (recursively) whose name ends with `suffix`, sorted; hidden folders and
/// build or run output are not the project's.
fn files_under(dir: &Path, suffix: &str) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        for entry in entries.flatten() {
            let path = entry.path();
            let name = entry.file_name().to_string_lossy().into_owned();
            if path.is_dir() {
                if !(name.starts_with('.') || name == "target" || name == "runs") {
                    stack.push(path);
                }
            } else if name.ends_with(suffix) {
                out.push(path);
            }
        }
    }
    out.sort();
    out
}

fn docs_pages() -> Vec<PathBuf> {
    let mut pages: Vec<PathBuf> = std::fs::read_dir(root().join("docs"))
        .expect("docs/ exists")
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "md"))
        .collect();
    pages.sort();
    pages
}

#[test]
fn the_readme_is_a_front_door() {
    let path = root().join("README.md");
    let text = read(&path);
    let lines = text.lines().count();
    assert!(
        lines <= README_MAX_LINES,
        "README.md is {lines} lines, more than {README_MAX_LINES}: move measurements to \
         docs/results.md and guides to a page of their own under docs/"
    );
    assert!(
        text.contains("make test"),
        "README.md shows the command that runs the tests"
    );
    let linked: Vec<PathBuf> = markdown::links(&text)
        .into_iter()
        .filter_map(|l| links::resolve(&path, &l.target).map(|(p, _)| p))
        .collect();
    let unlinked: Vec<String> = docs_pages()
        .into_iter()
        .filter(|page| !linked.iter().any(|l| l == page))
        .map(|p| p.display().to_string())
        .collect();
    assert!(
        unlinked.is_empty(),
        "README.md links every page under docs/; not linked: {unlinked:?}"
    );
    assert!(
        markdown::links(&text)
            .iter()
            .any(|l| l.image && l.target.starts_with("docs/")),
        "README.md shows a picture from docs/"
    );
}
