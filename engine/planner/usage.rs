//! What the planner's calls used: calls, retries, tokens in and out and wall time, per role
//! and per model, read off the call records of a run's transcript; and what that costs at
//! a price table (USD per million tokens). Calls answered from a recording (replay) sent no
//! request: they are counted apart and cost nothing.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::call::{CallRecord, CallSource};
use super::transcript::TranscriptEntry;

/// Usage of one set of calls.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Usage {
    /// Calls sent to the endpoint (at least one HTTP attempt).
    pub calls: u64,
    /// HTTP attempts after the first of a call (429, 5xx, timeouts...).
    pub retries: u64,
    /// Calls that got no usable reply.
    pub failed_calls: u64,
    pub prompt_tokens: u64,
    pub completion_tokens: u64,
    /// Prompt tokens the provider served from its prompt cache (part of `prompt_tokens`;
    /// counted only where the provider reports them).
    pub cached_tokens: u64,
    /// `cached_tokens / prompt_tokens`, 0..1 (0 without prompt tokens).
    pub cached_share: f64,
    /// Wall time of the calls, waits between attempts included.
    pub wall_s: f64,
}

impl Usage {
    fn add_call(&mut self, r: &CallRecord) {
        self.calls += 1;
        self.retries += r.attempts.len().saturating_sub(1) as u64;
        if r.outcome != super::call::CallOutcome::Ok {
            self.failed_calls += 1;
        }
        self.prompt_tokens += r.prompt_tokens.unwrap_or(0);
        self.completion_tokens += r.completion_tokens.unwrap_or(0);
        self.cached_tokens += r.cached_tokens.unwrap_or(0);
        self.wall_s += r.latency_ms as f64 / 1000.0;
        self.update_share();
    }

    fn update_share(&mut self) {
        self.cached_share = if self.prompt_tokens == 0 {
            0.0
        } else {
            (self.cached_tokens.min(self.prompt_tokens) as f64 / self.prompt_tokens as f64 * 1e4)
                .round()
                / 1e4
        };
    }

    pub fn add(&mut self, o: &Usage) {
        self.calls += o.calls;
        self.retries += o.retries;
        self.failed_calls += o.failed_calls;
        self.prompt_tokens += o.prompt_tokens;
        self.completion_tokens += o.completion_tokens;
        self.cached_tokens += o.cached_tokens;
        self.wall_s += o.wall_s;
        self.update_share();
    }
}

/// The usage of a run (metrics.json `usage`) or of an evaluation (summed over episodes).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct UsageReport {
    #[serde(flatten)]
    pub total: Usage,
    pub by_role: BTreeMap<String, Usage>,
    pub by_model: BTreeMap<String, Usage>,
    /// Calls answered from a recording: no request was sent, nothing is owed.
    pub replayed_calls: u64,
    /// Calls answered from the recording `--reuse` named (not in `replayed_calls`).
    #[serde(skip_serializing_if = "is_zero")]
    pub reused_calls: u64,
    /// What the reused calls used when they were recorded, per model: the saving.
    #[serde(skip_serializing_if = "BTreeMap::is_empty")]
    pub reused_by_model: BTreeMap<String, Usage>,
}

fn is_zero(n: &u64) -> bool {
    *n == 0
}

impl UsageReport {
    pub fn from_records<'a>(records: impl Iterator<Item = &'a CallRecord>) -> UsageReport {
        let mut u = UsageReport::default();
        for r in records {
            if r.source == CallSource::Reused {
                u.reused_calls += 1;
                u.reused_by_model
                    .entry(r.model.clone())
                    .or_default()
                    .add_call(r);
            } else if r.source != CallSource::Network {
                u.replayed_calls += 1;
            } else if !r.attempts.is_empty() {
                u.total.add_call(r);
                u.by_role.entry(r.role.to_string()).or_default().add_call(r);
                u.by_model.entry(r.model.clone()).or_default().add_call(r);
            }
        }
        u
    }

    pub fn from_transcript(entries: &[TranscriptEntry]) -> UsageReport {
        Self::from_records(entries.iter().map(|e| &e.record))
    }

    pub fn add(&mut self, o: &UsageReport) {
        self.total.add(&o.total);
        for (k, v) in &o.by_role {
            self.by_role.entry(k.clone()).or_default().add(v);
        }
        for (k, v) in &o.by_model {
            self.by_model.entry(k.clone()).or_default().add(v);
        }
        self.replayed_calls += o.replayed_calls;
        self.reused_calls += o.reused_calls;
        for (k, v) in &o.reused_by_model {
            self.reused_by_model.entry(k.clone()).or_default().add(v);
        }
    }

    /// Whether any planner call was made, replayed or reused.
    pub fn is_empty(&self) -> bool {
        self.total.calls == 0 && self.replayed_calls == 0 && self.reused_calls == 0
    }

    /// What the reused calls used when recorded (tokens, wall time), over all models.
    pub fn reused_usage(&self) -> Usage {
        let mut u = Usage::default();
        for v in self.reused_by_model.values() {
            u.add(v);
        }
        u
    }

    /// The reused calls as a report of their own, so a price table prices the saving.
    pub fn reused_report(&self) -> UsageReport {
        UsageReport {
            total: self.reused_usage(),
            by_model: self.reused_by_model.clone(),
            ..UsageReport::default()
        }
    }
}

/// USD per million tokens.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Price {
    pub input_usd_per_million: f64,
    pub output_usd_per_million: f64,
    /// Prompt tokens read from the provider's cache, where they cost less; absent = the
    /// input price.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cached_input_usd_per_million: Option<f64>,
}

/// A price for every model (`--price-in/--price-out`) and per model (a `--prices` file).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PriceTable {
    /// For models not listed under `models` (both or neither).
    #[serde(default)]
    pub input_usd_per_million: Option<f64>,
    #[serde(default)]
    pub output_usd_per_million: Option<f64>,
    /// With the two above: the price of cached prompt tokens (default the input price).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cached_input_usd_per_million: Option<f64>,
    #[serde(default)]
    pub models: BTreeMap<String, Price>,
}

/// Money owed for a usage report.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Cost {
    pub usd: f64,
    /// Models that made calls but have no price (their tokens are not in `usd`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub unpriced_models: Vec<String>,
}

#[derive(Debug, thiserror::Error)]
pub enum PriceError {
    #[error("cannot read price table {path}: {cause}")]
    Read {
        path: PathBuf,
        cause: std::io::Error,
    },
    #[error("price table {path}: {message}")]
    Parse { path: PathBuf, message: String },
    #[error("{0}")]
    Invalid(String),
}

impl Price {
    fn check(&self, what: &str) -> Result<(), PriceError> {
        for (name, v) in [
            ("input_usd_per_million", self.input_usd_per_million),
            ("output_usd_per_million", self.output_usd_per_million),
            (
                "cached_input_usd_per_million",
                self.cached_input_usd_per_million
                    .unwrap_or(self.input_usd_per_million),
            ),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(PriceError::Invalid(format!(
                    "{what}{name}: a price must be a finite number >= 0, got {v}"
                )));
            }
        }
        Ok(())
    }

    /// Cached prompt tokens at the cached price, the rest of the prompt at the input price.
    pub fn usd(&self, u: &Usage) -> f64 {
        let cached = u.cached_tokens.min(u.prompt_tokens);
        let cached_price = self
            .cached_input_usd_per_million
            .unwrap_or(self.input_usd_per_million);
        ((u.prompt_tokens - cached) as f64 * self.input_usd_per_million
            + cached as f64 * cached_price
            + u.completion_tokens as f64 * self.output_usd_per_million)
            / 1e6
    }
}

impl PriceTable {
    /// Reads a YAML table: `input_usd_per_million`, `output_usd_per_million` for every model
    /// and/or `models: {NAME: {input_usd_per_million, output_usd_per_million}}`.
    pub fn load(path: &Path) -> Result<PriceTable, PriceError> {
        let text = std::fs::read_to_string(path).map_err(|cause| PriceError::Read {
            path: path.to_path_buf(),
            cause,
        })?;
        let table: PriceTable = serde_yaml::from_str(&text).map_err(|e| PriceError::Parse {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
        table.check().map_err(|e| PriceError::Parse {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
        Ok(table)
    }

    /// `--price-in/--price-out`: one price for every model.
    pub fn flat(price: Price) -> PriceTable {
        PriceTable {
            input_usd_per_million: Some(price.input_usd_per_million),
            output_usd_per_million: Some(price.output_usd_per_million),
            cached_input_usd_per_million: price.cached_input_usd_per_million,
            models: BTreeMap::new(),
        }
    }

    /// The price of models not listed by name.
    pub fn default_price(&self) -> Option<Price> {
        Some(Price {
            input_usd_per_million: self.input_usd_per_million?,
            output_usd_per_million: self.output_usd_per_million?,
            cached_input_usd_per_million: self.cached_input_usd_per_million,
        })
    }

    pub fn check(&self) -> Result<(), PriceError> {
        if self.cached_input_usd_per_million.is_some() && self.input_usd_per_million.is_none() {
            return Err(PriceError::Invalid(
                "cached_input_usd_per_million goes with input_usd_per_million and output_usd_per_million".into(),
            ));
        }
        if self.input_usd_per_million.is_some() != self.output_usd_per_million.is_some() {
            return Err(PriceError::Invalid(
                "input_usd_per_million and output_usd_per_million go together".into(),
            ));
        }
        if let Some(p) = &self.default_price() {
            p.check("")?;
        }
        for (name, p) in &self.models {
            p.check(&format!("models.{name}."))?;
        }
        Ok(())
    }

    pub fn price_of(&self, model: &str) -> Option<Price> {
        self.models.get(model).copied().or(self.default_price())
    }

    /// The cost of `u`, model by model.
    pub fn cost(&self, u: &UsageReport) -> Cost {
        let mut c = Cost::default();
        for (model, usage) in &u.by_model {
            match self.price_of(model) {
                Some(p) => c.usd += p.usd(usage),
                None if usage.prompt_tokens + usage.completion_tokens > 0 => {
                    c.unpriced_models.push(model.clone())
                }
                None => {}
            }
        }
        c
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_price_table_reads_from_yaml_and_refuses_bad_prices() {
        let dir = std::env::temp_dir().join(format!("hvln-prices-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("dir");
        let good = dir.join("good.yaml");
        std::fs::write(
            &good,
            "input_usd_per_million: 2.5\noutput_usd_per_million: 10\nmodels:\n  small: {input_usd_per_million: 0.15, output_usd_per_million: 0.6}\n",
        )
        .expect("write");
        let t = PriceTable::load(&good).expect("loads");
        assert_eq!(
            t.price_of("small").map(|p| p.input_usd_per_million),
            Some(0.15)
        );
        assert_eq!(
            t.price_of("other").map(|p| p.output_usd_per_million),
            Some(10.0)
        );
        let bad = dir.join("bad.yaml");
        std::fs::write(
            &bad,
            "models:\n  m: {input_usd_per_million: -1, output_usd_per_million: 1}\n",
        )
        .expect("write");
        let e = PriceTable::load(&bad).expect_err("negative").to_string();
        assert!(
            e.contains("bad.yaml") && e.contains("models.m.input_usd_per_million"),
            "{e}"
        );
        let typo = dir.join("typo.yaml");
        std::fs::write(&typo, "input_usd_per_milion: 1\n").expect("write");
        let e = PriceTable::load(&typo).expect_err("typo").to_string();
        assert!(e.contains("typo.yaml"), "{e}");
    }

    #[test]
    fn cost_is_tokens_times_price_per_model() {
        let mut u = UsageReport::default();
        u.by_model.insert(
            "a".into(),
            Usage {
                prompt_tokens: 1_000_000,
                completion_tokens: 500_000,
                ..Usage::default()
            },
        );
        u.by_model.insert(
            "b".into(),
            Usage {
                prompt_tokens: 10,
                ..Usage::default()
            },
        );
        let t = PriceTable {
            input_usd_per_million: None,
            output_usd_per_million: None,
            cached_input_usd_per_million: None,
            models: [(
                "a".to_string(),
                Price {
                    input_usd_per_million: 2.0,
                    output_usd_per_million: 8.0,
                    cached_input_usd_per_million: None,
                },
            )]
            .into(),
        };
        let c = t.cost(&u);
        assert_eq!(c.usd, 6.0);
        assert_eq!(c.unpriced_models, ["b"]);
    }

    #[test]
    fn cached_tokens_are_counted_shared_and_priced_apart() {
        let mut u = Usage {
            prompt_tokens: 800_000,
            cached_tokens: 600_000,
            completion_tokens: 100_000,
            ..Usage::default()
        };
        u.update_share();
        assert_eq!(u.cached_share, 0.75);
        let mut sum = Usage::default();
        sum.add(&u);
        sum.add(&Usage {
            prompt_tokens: 200_000,
            ..Usage::default()
        });
        assert_eq!((sum.cached_tokens, sum.cached_share), (600_000, 0.6));
        let p = Price {
            input_usd_per_million: 2.0,
            output_usd_per_million: 8.0,
            cached_input_usd_per_million: Some(0.5),
        };
        // 200k uncached * $2/M + 600k cached * $0.5/M + 100k out * $8/M = 0.4 + 0.3 + 0.8.
        assert!((p.usd(&u) - 1.5).abs() < 1e-12, "{}", p.usd(&u));
        let plain = Price {
            cached_input_usd_per_million: None,
            ..p
        };
        assert!((plain.usd(&u) - 2.4).abs() < 1e-12);
    }
}
