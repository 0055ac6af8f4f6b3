//! The perception profiles (`clean | noisy | hard | calibrated`): one table,
//! `python_tools/perception_profiles.json`, read at run time from the same folder the Python
//! sensors import from, so the numbers a run records are the ones its sensors use.

use std::path::PathBuf;
use std::sync::OnceLock;

use serde_json::{Map, Value};

use super::project_root;

#[derive(Debug, Clone, thiserror::Error)]
#[error("{message} ({path})")]
pub struct ProfileError {
    pub message: String,
    pub path: String,
}

static PROFILES: OnceLock<Result<Map<String, Value>, ProfileError>> = OnceLock::new();

fn profiles_path() -> PathBuf {
    project_root()
        .join("python_tools")
        .join("perception_profiles.json")
}

fn load() -> Result<Map<String, Value>, ProfileError> {
    let path = profiles_path();
    let err = |message: String| ProfileError {
        message,
        path: path.display().to_string(),
    };
    let text = std::fs::read_to_string(&path).map_err(|e| err(format!("cannot read: {e}")))?;
    let doc: Value = serde_json::from_str(&text).map_err(|e| err(format!("not JSON: {e}")))?;
    let profiles = doc
        .get("profiles")
        .and_then(Value::as_object)
        .ok_or_else(|| err("no `profiles` map".into()))?;
    for (name, params) in profiles {
        let params = params
            .as_object()
            .ok_or_else(|| err(format!("profiles.{name}: expected a map of parameters")))?;
        if let Some((key, _)) = params.iter().find(|(_, v)| !v.is_number()) {
            return Err(err(format!("profiles.{name}.{key}: expected a number")));
        }
    }
    Ok(profiles.clone())
}

/// Every parameter of the profile `name`.
pub fn perception_profile(name: &str) -> Result<Map<String, Value>, ProfileError> {
    let profiles = PROFILES.get_or_init(load).as_ref().map_err(Clone::clone)?;
    profiles
        .get(name)
        .and_then(Value::as_object)
        .cloned()
        .ok_or_else(|| ProfileError {
            message: format!(
                "unknown perception profile `{name}` (expected {})",
                profiles.keys().cloned().collect::<Vec<_>>().join(" | ")
            ),
            path: profiles_path().display().to_string(),
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_profile_sets_the_same_parameters_and_clean_has_no_noise() {
        let keys = |name| {
            perception_profile(name)
                .expect(name)
                .keys()
                .cloned()
                .collect::<Vec<_>>()
        };
        assert_eq!(keys("clean"), keys("noisy"));
        assert_eq!(keys("clean"), keys("hard"));
        assert_eq!(keys("clean"), keys("calibrated"));
        let clean = perception_profile("clean").expect("clean");
        for key in [
            "miss_rate",
            "false_positive_rate",
            "lookalike_rate",
            "depth_noise_m",
            "verifier_error_close",
        ] {
            assert_eq!(clean[key], 0.0, "clean has no {key}");
        }
        let err = perception_profile("fuzzy").unwrap_err();
        assert!(
            err.to_string().starts_with(
                "unknown perception profile `fuzzy` (expected calibrated | clean | hard | noisy)"
            ),
            "{err}"
        );
    }
}
