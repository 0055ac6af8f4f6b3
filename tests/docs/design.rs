//! The design document is the repository's `docs/design.md`: code cites it by a section it
//! has, nothing cites a copy outside the repository, and its scenario example (§9, the
//! format's contract) loads as written.

use super::{project_files, read, root};

const DESIGN: &str = "docs/design.md";

/// Files that may cite the design: code, scripts, scenarios, configuration and documentation.
const CITING: [&str; 11] = [
    ".rs", ".py", ".rhai", ".yaml", ".yml", ".json", ".md", ".sh", ".toml", ".sbatch", "Makefile",
];

/// The section numbers of the design page (`## 9. Scenario format` -> 9).
fn sections() -> Vec<u32> {
    read(&root().join(DESIGN))
        .lines()
        .filter_map(|l| l.strip_prefix("## "))
        .filter_map(|h| h.split('.').next()?.trim().parse().ok())
        .collect()
}

#[test]
fn code_cites_the_design_in_the_repository_by_a_section_it_has() {
    let root = root();
    let sections = sections();
    assert!(
        sections.len() >= 12,
        "{DESIGN} has its sections: {sections:?}"
    );
    // Spelled in two parts so this file does not cite what it looks for.
    let old = [format!("{}.md", "DESIGN"), format!("{} §", "DESIGN")];
    let mut wrong = Vec::new();
    let mut citations = 0;
    for file in project_files("") {
        let name = file.file_name().unwrap_or_default().to_string_lossy();
        if !CITING.iter().any(|s| name.ends_with(s)) || file.starts_with(root.join("tests/docs")) {
            continue;
        }
        let Ok(text) = std::fs::read_to_string(&file) else {
            continue; // not text
        };
        let rel = file
            .strip_prefix(&root)
            .unwrap_or(&file)
            .display()
            .to_string();
        for (i, line) in text.lines().enumerate() {
            if old.iter().any(|o| line.contains(o.as_str())) {
                wrong.push(format!(
                    "{rel}:{}: cites a design document outside the repository: {}",
                    i + 1,
                    line.trim()
                ));
            }
            let mut rest = line;
            while let Some(k) = rest.find("design.md §") {
                rest = &rest[k + "design.md §".len()..];
                citations += 1;
                let number: String = rest.chars().take_while(char::is_ascii_digit).collect();
                if !number.parse::<u32>().is_ok_and(|n| sections.contains(&n)) {
                    wrong.push(format!(
                        "{rel}:{}: cites §{number}, which {DESIGN} does not have",
                        i + 1
                    ));
                }
            }
        }
    }
    assert!(
        citations > 10,
        "only {citations} citations of {DESIGN} found"
    );
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

#[test]
fn the_design_scenario_example_loads() {
    let text = read(&root().join(DESIGN));
    let section = text
        .split("\n## 9.")
        .nth(1)
        .expect("docs/design.md has a §9");
    let example = section
        .split("```yaml\n")
        .nth(1)
        .and_then(|b| b.split("\n```").next())
        .expect("§9 shows a yaml example");
    let scenario = harnessvln::scenario::from_str(example, DESIGN)
        .unwrap_or_else(|e| panic!("the §9 example of {DESIGN} loads: {e}"));
    assert_eq!(scenario.name, "objectnav-next-room");
}
