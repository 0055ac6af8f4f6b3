//! Every relative link in the project's Markdown reaches a file or folder of the repository,
//! and an `#anchor` into a Markdown file names one of its headings.

use std::path::{Path, PathBuf};

use super::{markdown, project_files, read, root};

/// The file a relative link of `from` points at, and its anchor (`None` for a web link).
pub fn resolve(from: &Path, target: &str) -> Option<(PathBuf, String)> {
    if target.contains("://") || target.starts_with("mailto:") || target.is_empty() {
        return None;
    }
    let (path, anchor) = target.split_once('#').unwrap_or((target, ""));
    let path = path.replace("%20", " ");
    let file = if path.is_empty() {
        from.to_path_buf()
    } else if let Some(rooted) = path.strip_prefix('/') {
        root().join(rooted)
    } else {
        from.parent().expect("a file has a folder").join(path)
    };
    Some((normalise(&file), anchor.to_string()))
}

/// `a/b/../c` -> `a/c` without touching the file system (the target may not exist).
fn normalise(path: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for part in path.components() {
        match part {
            std::path::Component::ParentDir => {
                out.pop();
            }
            std::path::Component::CurDir => {}
            other => out.push(other),
        }
    }
    out
}

#[test]
fn every_relative_link_resolves() {
    let root = root();
    let pages = project_files(".md");
    assert!(
        pages.contains(&root.join("README.md"))
            && pages.iter().any(|p| p.starts_with(root.join("docs"))),
        "the walk finds README.md and docs/: {pages:?}"
    );
    let mut broken = Vec::new();
    let mut checked = 0;
    for page in &pages {
        for link in markdown::links(&read(page)) {
            let Some((file, anchor)) = resolve(page, &link.target) else {
                continue;
            };
            checked += 1;
            let at = format!(
                "{}:{}: {}",
                page.strip_prefix(&root).unwrap_or(page).display(),
                link.line,
                link.target
            );
            if !file.starts_with(&root) {
                broken.push(format!("{at}: outside the repository"));
            } else if !file.exists() {
                broken.push(format!("{at}: no such file"));
            } else if !anchor.is_empty()
                && file.extension().is_some_and(|x| x == "md")
                && !markdown::anchors(&read(&file)).contains(&anchor)
            {
                broken.push(format!("{at}: no heading with the anchor #{anchor}"));
            }
        }
    }
    assert!(checked > 20, "only {checked} relative links found");
    assert!(broken.is_empty(), "broken links:\n{}", broken.join("\n"));
}
