//! `harnessvln eval --ablate`: the cumulative variants of the paper's Table 3 — base (memory,
//! graph and stop validation off), +Mem, +Graph, +Stop (the full harness) — on the same
//! episodes, each into its own folder `DIR/<variant>/`, then one table.

use std::path::PathBuf;

use super::error::Result;
use super::options::EvalOptions;
use super::runner::{EvalOutcome, run_eval, write_atomic};
use super::tables::{AblationRow, ablation_csv, ablation_markdown};

/// (folder, memory, graph, stop), cumulative.
pub const VARIANTS: &[(&str, bool, bool, bool)] = &[
    ("base", false, false, false),
    ("mem", true, false, false),
    ("mem-graph", true, true, false),
    ("full", true, true, true),
];

pub struct AblationOutcome {
    pub out: PathBuf,
    pub variants: Vec<(&'static str, EvalOutcome)>,
    pub table_md: String,
}

pub fn run_ablation(opts: &EvalOptions) -> Result<AblationOutcome> {
    let mut variants = Vec::new();
    for &(name, memory, graph, stop) in VARIANTS {
        let mut o = opts.clone();
        o.out = opts.out.join(name);
        o.overrides.memory = Some(memory);
        o.overrides.graph = Some(graph);
        o.overrides.stop_validation = Some(stop);
        if opts.progress {
            eprintln!(
                "ablation variant '{name}': memory {memory}, graph {graph}, stop validation {stop}"
            );
        }
        variants.push((name, run_eval(&o)?));
    }
    let rows: Vec<AblationRow<'_>> = VARIANTS
        .iter()
        .zip(&variants)
        .map(|(&(_, memory, graph, stop), (_, outcome))| AblationRow {
            memory,
            graph,
            stop,
            summary: &outcome.summary,
        })
        .collect();
    let table_md = ablation_markdown(&rows);
    let table_csv = ablation_csv(&rows);
    std::fs::create_dir_all(&opts.out).map_err(super::error::io("create directory", &opts.out))?;
    write_atomic(&opts.out.join("ablation.md"), table_md.as_bytes())?;
    write_atomic(&opts.out.join("ablation.csv"), table_csv.as_bytes())?;
    Ok(AblationOutcome {
        out: opts.out.clone(),
        variants,
        table_md,
    })
}
