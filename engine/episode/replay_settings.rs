//! A replay runs under the settings its recording ran under (run.json): step cap, seed,
//! perception profile, harness switches and the planner-config file it kept, so the same
//! requests come up in the same order. A flag that names another value wins, with a notice
//! that decisions may part from the recording.

use std::path::Path;

use serde_json::Value;

use crate::eval::RunOverrides;
use crate::scenario::{DetectorKind, PerceptionProfile, Scenario};

/// What a recorded run.json says it ran under (absent where it does not say).
#[derive(Debug, Default, PartialEq)]
struct Recorded {
    max_steps: Option<u32>,
    seed: Option<u64>,
    profile: Option<PerceptionProfile>,
    detector: Option<DetectorKind>,
    memory: Option<bool>,
    graph: Option<bool>,
    stop_validation: Option<bool>,
}

fn recorded(run_json: &Value) -> Recorded {
    let switch = |k: &str| run_json["harness"][k].as_bool();
    Recorded {
        max_steps: run_json["max_steps"]
            .as_u64()
            .and_then(|n| u32::try_from(n).ok()),
        seed: run_json["seed"].as_u64(),
        profile: serde_json::from_value(run_json["perception"]["profile"].clone()).ok(),
        detector: serde_json::from_value(run_json["perception"]["detector"].clone()).ok(),
        memory: switch("memory"),
        graph: switch("graph"),
        stop_validation: switch("stop_validation"),
    }
}

/// One setting: the recorded value unless a flag names another, which wins with a notice.
fn settle<T: PartialEq + std::fmt::Display + Copy>(
    flag: &str,
    given: Option<T>,
    recorded: Option<T>,
    target: &mut T,
    notices: &mut Vec<String>,
) {
    match (given, recorded) {
        (Some(g), Some(r)) if g != r => notices.push(format!(
            "replaying with {flag} {g}; recorded {r}: decisions may part from the recording"
        )),
        (None, Some(r)) => *target = r,
        _ => {}
    }
}

fn on_off(b: bool) -> OnOff {
    OnOff(b)
}

#[derive(PartialEq, Clone, Copy)]
struct OnOff(bool);

impl std::fmt::Display for OnOff {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(if self.0 { "on" } else { "off" })
    }
}

/// For a replay, the recording's settings under the flags, each flag that differs from the
/// recording said on stderr.
pub fn settle_replay(s: &mut Scenario, o: &RunOverrides) {
    if s.planner.kind != crate::scenario::PlannerKind::Replay {
        return;
    }
    let Some(from) = s.planner.from.clone() else {
        return;
    };
    for notice in apply_recorded(s, o, Path::new(&from)) {
        eprintln!("harnessvln: notice: {notice}");
    }
}

/// Lay the recording's settings under the flags for a replay from `from`; the notices for
/// flags that differ from the recording. Without a readable run.json nothing changes.
pub fn apply_recorded(s: &mut Scenario, o: &RunOverrides, from: &Path) -> Vec<String> {
    let Some(run_json) = std::fs::read_to_string(from.join(crate::record::RUN_FILE))
        .ok()
        .and_then(|t| serde_json::from_str::<Value>(&t).ok())
    else {
        return Vec::new();
    };
    let r = recorded(&run_json);
    let mut notices = Vec::new();
    let mut max_steps = s.max_steps();
    settle(
        "--max-steps",
        o.max_steps,
        r.max_steps,
        &mut max_steps,
        &mut notices,
    );
    s.limits.max_steps = Some(max_steps);
    settle("--seed", o.seed, r.seed, &mut s.seed, &mut notices);
    settle(
        "--profile",
        o.profile,
        r.profile,
        &mut s.perception.profile,
        &mut notices,
    );
    settle(
        "--detector",
        o.detector,
        r.detector,
        &mut s.perception.detector,
        &mut notices,
    );
    for (flag, given, rec, target) in [
        ("--memory", o.memory, r.memory, &mut s.harness.memory),
        ("--graph", o.graph, r.graph, &mut s.harness.graph),
        (
            "--stop-validation",
            o.stop_validation,
            r.stop_validation,
            &mut s.harness.stop_validation,
        ),
    ] {
        let mut v = on_off(*target);
        settle(
            flag,
            given.map(on_off),
            rec.map(on_off),
            &mut v,
            &mut notices,
        );
        *target = v.0;
    }
    // The planner settings the recording was made with (its kept --planner-config), so
    // the requests hash as recorded.
    let kept = from.join("planner_config.yaml");
    if o.planner_config.is_none()
        && kept.is_file()
        && let Ok(file) = crate::scenario::load_planner_file(&kept)
    {
        let (kind, source) = (s.planner.kind, s.planner.from.clone());
        s.planner.overlay(&file.spec, false);
        (s.planner.kind, s.planner.from) = (kind, source);
    }
    notices
}
