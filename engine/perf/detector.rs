//! `harnessvln bench detector SUITE`: the real detector (NanoDet) against the sensor model on
//! the same rendered views of a suite's furnished houses, counted the same way against the
//! segmentation (python_tools/calibration/). Prints per class recall by distance bin,
//! precision, look-alike rate, structure false positives and hit score quantiles, measured
//! next to the `noisy` and `calibrated` profiles; `--fit` fits `calibrated` on these frames
//! and writes it into python_tools/perception_profiles.json, `--check SUITE2` compares the
//! calibrated rates with the measured ones on a second suite's frames.

use std::fmt;
use std::path::{Path, PathBuf};

use pyo3::prelude::*;
use serde_json::Value;

use crate::python::{ensure_initialized, py_error};
use crate::state::SensorError;

#[derive(Debug, thiserror::Error)]
pub enum DetectorBenchError {
    #[error("bench detector failed: {}", .0.traceback)]
    Python(#[from] SensorError),
    #[error("bench detector: the calibration returned malformed JSON: {0}")]
    Json(#[from] serde_json::Error),
    #[error("bench detector: {0} does not exist")]
    NoSuite(PathBuf),
}

/// What to run.
#[derive(Debug, Clone)]
pub struct DetectorBenchArgs {
    pub suite: PathBuf,
    pub fit: bool,
    pub check: Option<PathBuf>,
    pub frames_per_object: usize,
    pub json: Option<PathBuf>,
}

/// The calibration's result: tables, fitted profile, statistics (the JSON of `--json`).
#[derive(Debug, Clone)]
pub struct DetectorBenchReport {
    pub result: Value,
}

impl DetectorBenchReport {
    /// Whether every calibrated rate on the held-out suite is within the tolerance (None
    /// without --check or without a calibrated profile).
    pub fn check_ok(&self) -> Option<bool> {
        self.result.get("check_ok").and_then(Value::as_bool)
    }
}

fn cell(v: &Value) -> String {
    match v {
        Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

impl fmt::Display for DetectorBenchReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let empty = Vec::new();
        let tables = self
            .result
            .get("tables")
            .and_then(Value::as_array)
            .unwrap_or(&empty);
        for table in tables {
            let title = table.get("title").map(cell).unwrap_or_default();
            writeln!(f, "\n== {title}")?;
            let mut rows: Vec<Vec<String>> = Vec::new();
            if let Some(cols) = table.get("columns").and_then(Value::as_array) {
                rows.push(cols.iter().map(cell).collect());
            }
            for row in table
                .get("rows")
                .and_then(Value::as_array)
                .unwrap_or(&empty)
            {
                rows.push(
                    row.as_array()
                        .map(|r| r.iter().map(cell).collect())
                        .unwrap_or_default(),
                );
            }
            let n = rows.iter().map(Vec::len).max().unwrap_or(0);
            let widths: Vec<usize> = (0..n)
                .map(|i| {
                    rows.iter()
                        .filter_map(|r| r.get(i))
                        .map(|c| c.chars().count())
                        .max()
                        .unwrap_or(0)
                })
                .collect();
            for row in &rows {
                let line: Vec<String> = row
                    .iter()
                    .zip(&widths)
                    .map(|(c, w)| format!("{c:<w$}"))
                    .collect();
                writeln!(f, "{}", line.join("  ").trim_end())?;
            }
        }
        if let Some(p) = self.result.get("profile").and_then(Value::as_object) {
            let values: Vec<String> = p.iter().map(|(k, v)| format!("{k} {v}")).collect();
            let written = self
                .result
                .get("written")
                .map(|w| format!(" (written to {})", cell(w)))
                .unwrap_or_default();
            writeln!(f, "\ncalibrated{written}: {}", values.join(", "))?;
        }
        Ok(())
    }
}

/// Run the calibration in the embedded interpreter (progress lines go to stderr).
pub fn run_detector_bench(
    args: &DetectorBenchArgs,
) -> Result<DetectorBenchReport, DetectorBenchError> {
    for p in std::iter::once(&args.suite).chain(args.check.as_ref()) {
        if !p.exists() {
            return Err(DetectorBenchError::NoSuite(p.clone()));
        }
    }
    ensure_initialized()?;
    let path_str = |p: &Path| p.display().to_string();
    let text: String = Python::attach(|py| {
        let inner = || -> PyResult<String> {
            let bench = py.import("calibration.bench")?;
            let result = bench.getattr("run")?.call1((
                path_str(&args.suite),
                args.fit,
                args.check.as_deref().map(path_str),
                args.frames_per_object,
                args.json.as_deref().map(path_str),
            ))?;
            result.extract()
        };
        inner().map_err(|e| py_error(py, e))
    })?;
    Ok(DetectorBenchReport {
        result: serde_json::from_str(&text)?,
    })
}
