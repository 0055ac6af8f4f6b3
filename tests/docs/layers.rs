//! The README's "Where things live" against the real imports: every engine module is listed
//! once, and a module imports only modules in rows below its own. The imports are the
//! `crate::<module>` paths of the module's files, read with comments, strings and
//! `#[cfg(test)]` items (and the files such a `mod x;` declares) left out: what the library
//! is built from, not what its tests use.

use std::collections::{BTreeMap, BTreeSet, HashSet};
use std::path::{Path, PathBuf};

use super::{files_under, read, root};

const START: &str = "<!-- layers -->";
const END: &str = "<!-- /layers -->";

/// Code only: comments, string and character literals become spaces (newlines stay), so
/// neither a braces count nor a `crate::` search is misled by text.
fn code_only(src: &str) -> String {
    let s: Vec<char> = src.chars().collect();
    let n = s.len();
    let mut out = String::with_capacity(src.len());
    let blank = |out: &mut String, part: &[char]| {
        out.extend(part.iter().map(|&c| if c == '\n' { '\n' } else { ' ' }));
    };
    let ident = |c: char| c.is_alphanumeric() || c == '_';
    let mut i = 0;
    while i < n {
        let c = s[i];
        let next = s.get(i + 1).copied();
        if c == '/' && next == Some('/') {
            let end = (i..n).find(|&k| s[k] == '\n').unwrap_or(n);
            blank(&mut out, &s[i..end]);
            i = end;
        } else if c == '/' && next == Some('*') {
            let (mut depth, mut k) = (0, i);
            while k < n {
                if s[k] == '/' && s.get(k + 1) == Some(&'*') {
                    depth += 1;
                    k += 2;
                } else if s[k] == '*' && s.get(k + 1) == Some(&'/') {
                    depth -= 1;
                    k += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    k += 1;
                }
            }
            blank(&mut out, &s[i..k.min(n)]);
            i = k.min(n);
        } else if (c == 'r' || c == 'b')
            && (i == 0 || !ident(s[i - 1]))
            && let Some(end) = raw_string_end(&s, i)
        {
            blank(&mut out, &s[i..end]);
            i = end;
        } else if c == '"' {
            let mut k = i + 1;
            while k < n && s[k] != '"' {
                k += if s[k] == '\\' { 2 } else { 1 };
            }
            let end = (k + 1).min(n);
            blank(&mut out, &s[i..end]);
            i = end;
        } else if c == '\'' && next == Some('\\') {
            let end = (i + 2..n).find(|&k| s[k] == '\'').map_or(n, |k| k + 1);
            blank(&mut out, &s[i..end]);
            i = end;
        } else if c == '\'' && s.get(i + 2) == Some(&'\'') {
            blank(&mut out, &s[i..i + 3]);
            i += 3;
        } else {
            out.push(c);
            i += 1;
        }
    }
    out
}

/// Where a raw (`r"…"`, `r#"…"#`, `br"…"`) or byte (`b"…"`) string starting at `i` ends.
fn raw_string_end(s: &[char], i: usize) -> Option<usize> {
    let mut k = i;
    if s[k] == 'b' {
        k += 1;
        if s.get(k) == Some(&'"') {
            let mut j = k + 1;
            while j < s.len() && s[j] != '"' {
                j += if s[j] == '\\' { 2 } else { 1 };
            }
            return Some((j + 1).min(s.len()));
        }
    }
    if s.get(k) != Some(&'r') {
        return None;
    }
    k += 1;
    let hashes = s[k..].iter().take_while(|&&c| c == '#').count();
    k += hashes;
    if s.get(k) != Some(&'"') {
        return None;
    }
    let mut j = k + 1;
    while j < s.len() {
        if s[j] == '"'
            && s[j + 1..]
                .iter()
                .take(hashes)
                .filter(|&&c| c == '#')
                .count()
                == hashes
        {
            return Some(j + 1 + hashes);
        }
        j += 1;
    }
    Some(s.len())
}

/// Where the item starting at `i` ends: its `;` or its closing brace, outside brackets.
fn item_end(s: &[char], mut i: usize) -> usize {
    let mut depth = 0i32;
    while i < s.len() {
        match s[i] {
            '{' | '(' | '[' => depth += 1,
            '}' | ')' | ']' => {
                depth -= 1;
                if depth == 0 && s[i] == '}' {
                    return i + 1;
                }
            }
            ';' if depth == 0 => return i + 1,
            _ => {}
        }
        i += 1;
    }
    s.len()
}

/// The code with every `#[cfg(test)]` item removed, and the names of the modules declared
/// as `#[cfg(test)] mod name;` (their files are test code too).
fn without_test_items(code: &str) -> (String, Vec<String>) {
    const CFG_TEST: &str = "#[cfg(test)]";
    let s: Vec<char> = code.chars().collect();
    let pattern: Vec<char> = CFG_TEST.chars().collect();
    let mut out = String::new();
    let mut test_mods = Vec::new();
    let mut i = 0;
    while i < s.len() {
        if !s[i..].starts_with(&pattern) {
            out.push(s[i]);
            i += 1;
            continue;
        }
        let item = i + pattern.len();
        let end = item_end(&s, item);
        let text: String = s[item..end].iter().collect();
        let words: Vec<&str> = text
            .split(|c: char| c.is_whitespace() || c == ';')
            .filter(|w| !w.is_empty())
            .collect();
        if text.trim_end().ends_with(';')
            && let Some(k) = words.iter().position(|&w| w == "mod")
            && let Some(name) = words.get(k + 1)
        {
            test_mods.push(name.to_string());
        }
        i = end;
    }
    (out, test_mods)
}

/// The crate modules a piece of code names: `crate::a::…` and `crate::{a::…, b}`.
fn crate_refs(code: &str) -> BTreeSet<String> {
    let s: Vec<char> = code.chars().collect();
    let ident = |c: char| c.is_alphanumeric() || c == '_';
    let skip_ws = |mut k: usize| {
        while k < s.len() && s[k].is_whitespace() {
            k += 1;
        }
        k
    };
    let word = |k: usize| -> String { s[k..].iter().take_while(|&&c| ident(c)).collect() };
    let mut out = BTreeSet::new();
    let keyword: Vec<char> = "crate".chars().collect();
    for i in 0..s.len() {
        if !s[i..].starts_with(&keyword) || (i > 0 && ident(s[i - 1])) {
            continue;
        }
        let mut k = skip_ws(i + keyword.len());
        if !(s.get(k) == Some(&':') && s.get(k + 1) == Some(&':')) {
            continue;
        }
        k = skip_ws(k + 2);
        if s.get(k) == Some(&'{') {
            // Top-level entries of the group: the first word of each.
            let end = item_end(&s, k);
            let mut depth = 0;
            let mut start = k + 1;
            for (j, &c) in s.iter().enumerate().take(end).skip(k) {
                match c {
                    '{' => depth += 1,
                    '}' => depth -= 1,
                    _ => {}
                }
                if (c == ',' && depth == 1) || j + 1 == end {
                    let name = word(skip_ws(start));
                    if !name.is_empty() && name != "self" {
                        out.insert(name);
                    }
                    start = j + 1;
                }
            }
        } else {
            let name = word(k);
            if !name.is_empty() {
                out.insert(name);
            }
        }
    }
    out
}

/// engine/<module>/ or engine/<module>.rs, without lib.rs and main.rs.
fn engine_modules(engine: &Path) -> BTreeSet<String> {
    std::fs::read_dir(engine)
        .expect("engine/")
        .flatten()
        .filter_map(|e| {
            let name = e.file_name().to_string_lossy().into_owned();
            if e.path().is_dir() {
                Some(name)
            } else {
                let stem = name.strip_suffix(".rs")?;
                (stem != "lib" && stem != "main").then(|| stem.to_string())
            }
        })
        .collect()
}

/// Each engine module and the other engine modules its library code imports.
fn imports(engine: &Path) -> BTreeMap<String, BTreeSet<String>> {
    let modules = engine_modules(engine);
    let files = files_under(engine, ".rs");
    let mut code = BTreeMap::new();
    let mut test_files = HashSet::new();
    for file in &files {
        let (lib_code, test_mods) = without_test_items(&code_only(&read(file)));
        let name = file.file_name().expect("a file name").to_string_lossy();
        let dir = file.parent().expect("a folder");
        let base = if name == "mod.rs" || name == "lib.rs" {
            dir.to_path_buf()
        } else {
            dir.join(name.trim_end_matches(".rs"))
        };
        for m in test_mods {
            test_files.insert(base.join(format!("{m}.rs")));
            test_files.insert(base.join(&m).join("mod.rs"));
        }
        code.insert(file.clone(), lib_code);
    }
    let mut out: BTreeMap<String, BTreeSet<String>> = modules
        .iter()
        .map(|m| (m.clone(), BTreeSet::new()))
        .collect();
    for (file, text) in &code {
        if test_files.contains(file) {
            continue;
        }
        let rel = file.strip_prefix(engine).expect("under engine/");
        let first = rel
            .components()
            .next()
            .expect("a path")
            .as_os_str()
            .to_string_lossy();
        let module = first.trim_end_matches(".rs").to_string();
        let Some(deps) = out.get_mut(&module) else {
            continue; // lib.rs, main.rs
        };
        deps.extend(
            crate_refs(text)
                .into_iter()
                .filter(|d| *d != module && modules.contains(d)),
        );
    }
    out
}

/// The rows of the README's layer table, top to bottom, each the names in its first cell
/// as written (`cli/`, `limits.rs`).
fn readme_rows(readme: &str) -> Vec<Vec<String>> {
    let start = readme
        .find(START)
        .unwrap_or_else(|| panic!("README.md marks its folder list with {START}"));
    let end = readme[start..]
        .find(END)
        .unwrap_or_else(|| panic!("README.md ends its folder list with {END}"));
    readme[start + START.len()..start + end]
        .lines()
        .filter(|l| l.trim_start().starts_with('|'))
        .skip(2) // header and separator
        .map(|row| {
            let first = row
                .trim()
                .trim_start_matches('|')
                .split('|')
                .next()
                .unwrap_or("");
            first
                .split('`')
                .skip(1)
                .step_by(2)
                .map(str::to_string)
                .collect()
        })
        .collect()
}

/// A valid order, top (imports most) to bottom, for the failure message.
fn suggested_order(imports: &BTreeMap<String, BTreeSet<String>>) -> Vec<String> {
    fn depth(
        m: &str,
        imports: &BTreeMap<String, BTreeSet<String>>,
        memo: &mut BTreeMap<String, usize>,
        path: &mut Vec<String>,
    ) -> usize {
        if let Some(&d) = memo.get(m) {
            return d;
        }
        if path.iter().any(|p| p == m) {
            panic!(
                "the engine's imports form a cycle: {} -> {m}",
                path.join(" -> ")
            );
        }
        path.push(m.to_string());
        let d = imports[m]
            .iter()
            .map(|dep| depth(dep, imports, memo, path) + 1)
            .max()
            .unwrap_or(0);
        path.pop();
        memo.insert(m.to_string(), d);
        d
    }
    let mut memo = BTreeMap::new();
    let mut order: Vec<(usize, String)> = imports
        .keys()
        .map(|m| (depth(m, imports, &mut memo, &mut Vec::new()), m.clone()))
        .collect();
    order.sort_by(|a, b| b.0.cmp(&a.0).then(a.1.cmp(&b.1)));
    order.into_iter().map(|(_, m)| m).collect()
}

/// What is wrong with `rows` as a layering of `imports` (empty: nothing).
fn layering_errors(
    rows: &[Vec<String>],
    imports: &BTreeMap<String, BTreeSet<String>>,
    engine: &Path,
) -> Vec<String> {
    let mut errors = Vec::new();
    let mut row_of = BTreeMap::new();
    for (i, row) in rows.iter().enumerate() {
        for written in row {
            let (name, is_dir) = match written.strip_suffix('/') {
                Some(dir) => (dir.to_string(), true),
                None => (written.trim_end_matches(".rs").to_string(), false),
            };
            let exists = if is_dir {
                engine.join(&name).is_dir()
            } else {
                engine.join(written).is_file()
            };
            if !exists || !imports.contains_key(&name) {
                errors.push(format!("`{written}` is listed but is no engine module"));
            }
            if row_of.insert(name.clone(), i).is_some() {
                errors.push(format!("`{written}` is listed twice"));
            }
        }
    }
    for module in imports.keys() {
        if !row_of.contains_key(module) {
            errors.push(format!("engine module `{module}` is not listed"));
        }
    }
    for (module, deps) in imports {
        let Some(&row) = row_of.get(module) else {
            continue;
        };
        for dep in deps {
            if let Some(&dep_row) = row_of.get(dep)
                && dep_row <= row
            {
                errors.push(format!(
                    "`{module}` (row {}) imports `{dep}` (row {}), which is not below it",
                    row + 1,
                    dep_row + 1
                ));
            }
        }
    }
    errors
}

#[test]
fn the_readme_layers_follow_the_real_imports() {
    let engine = root().join("engine");
    let imports = imports(&engine);
    assert!(
        imports.values().map(BTreeSet::len).sum::<usize>() > imports.len(),
        "the scan finds the engine's imports: {imports:?}"
    );
    let rows = readme_rows(&read(&root().join("README.md")));
    let errors = layering_errors(&rows, &imports, &engine);
    let listing: Vec<String> = imports
        .iter()
        .map(|(m, deps)| {
            format!(
                "  {m} -> {}",
                deps.iter().cloned().collect::<Vec<_>>().join(", ")
            )
        })
        .collect();
    assert!(
        errors.is_empty(),
        "README.md's folder list is not a layering of the real imports:\n{}\n\n\
         the imports:\n{}\n\none order that is (top to bottom): {}",
        errors.join("\n"),
        listing.join("\n"),
        suggested_order(&imports).join(", ")
    );
}

#[test]
fn the_scanner_reads_imports_and_leaves_out_text_and_tests() {
    let src = r##"
use crate::state::Pose2;
use crate::{geometry::Grid, memory, self};
// use crate::eval::Not;
/* crate::report */
const S: &str = "crate::cli";
const R: &str = r#"crate::bench"#;
const C: char = '{';
pub(crate) fn f() -> u32 { crate::jpeg::encode() }
#[cfg(test)]
mod tests {
    use crate::perf::Bench;
    fn g() { let _ = "}"; }
}
#[cfg(test)]
mod more;
fn h() -> crate::limits::Bound { bound() }
"##;
    let (code, test_mods) = without_test_items(&code_only(src));
    let refs: Vec<String> = crate_refs(&code).into_iter().collect();
    assert_eq!(refs, ["geometry", "jpeg", "limits", "memory", "state"]);
    assert_eq!(test_mods, ["more"]);
}

#[test]
fn a_module_listed_too_high_or_left_out_is_an_error() {
    let imports: BTreeMap<String, BTreeSet<String>> = [
        ("cli", vec!["episode", "state"]),
        ("episode", vec!["state"]),
        ("state", vec![]),
    ]
    .into_iter()
    .map(|(m, d)| (m.to_string(), d.into_iter().map(str::to_string).collect()))
    .collect();
    let engine = PathBuf::from("/nonexistent");
    let rows = |names: &[&str]| -> Vec<Vec<String>> {
        names.iter().map(|n| vec![n.to_string()]).collect()
    };
    // Only the order matters here; the paths do not exist, so filter those messages out.
    let order_errors = |r: &[Vec<String>]| -> Vec<String> {
        layering_errors(r, &imports, &engine)
            .into_iter()
            .filter(|e| !e.contains("no engine module"))
            .collect()
    };
    assert!(order_errors(&rows(&["cli/", "episode/", "state/"])).is_empty());
    let swapped = order_errors(&rows(&["episode/", "cli/", "state/"]));
    assert_eq!(
        swapped,
        ["`cli` (row 2) imports `episode` (row 1), which is not below it"]
    );
    let same_row = order_errors(&[
        vec!["cli/".into(), "episode/".into()],
        vec!["state/".into()],
    ]);
    assert_eq!(same_row.len(), 1, "{same_row:?}");
    let missing = order_errors(&rows(&["cli/", "state/"]));
    assert_eq!(missing, ["engine module `episode` is not listed"]);
    assert_eq!(suggested_order(&imports), ["cli", "episode", "state"]);
}
