use serde::Serialize;

use crate::state::DepthStats;
use crate::state::StopConfig;

/// What the harness measured when a stop was requested.
#[derive(Debug, Clone, PartialEq)]
pub struct StopInputs {
    /// The target is visibly supported on a fresh, pose-aligned view.
    pub semantic: bool,
    pub semantic_detail: String,
    /// Fresh depth at the box anchor, if the depth tool could measure it.
    pub depth: Option<DepthStats>,
    /// Distance from the agent to the projected navigation target, if one exists.
    pub projected_dist_m: Option<f64>,
    /// Steps since the target was last seen (grounded), for the projected fallback.
    pub target_age_steps: Option<u32>,
    /// The task policy's completion criterion.
    pub progress: bool,
    pub progress_detail: String,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum GeometricMode {
    Depth,
    Projected,
    Unavailable,
}

/// The three checks with the values they were decided on (recorded in events.jsonl).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StopChecks {
    pub semantic: bool,
    pub geometric: bool,
    pub progress: bool,
    pub mode: GeometricMode,
    pub depth_median_m: Option<f64>,
    pub depth_std_m: Option<f64>,
    pub projected_dist_m: Option<f64>,
    pub accepted: bool,
    /// Pending middle route segments, or other remarks on an accepted stop.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
    /// First failing check as a reason code, `ok` when accepted.
    pub reason: String,
    pub detail: String,
}

/// `a <= b` or `a > b`, as the rejection message shows the measured value.
fn cmp(pass: bool) -> &'static str {
    if pass { "<=" } else { ">" }
}

/// Paper appendix "Geometric stop validation": fresh depth is the median of the patch at
/// the box anchor, trusted only when its std is at most `depth_std_max_m`, passing when
/// at most `depth_pass_m`; unavailable, unreliable or clipped depth (the far plane,
/// `depth_clip_m`, says nothing about where the object is) falls back to the distance to
/// the projected navigation target (`projected_target_pass_m`), and only for a target seen
/// within `projected_max_age_steps` (an old projection is not evidence about now).
pub fn evaluate_stop(inputs: &StopInputs, cfg: &StopConfig) -> StopChecks {
    let reliable = inputs.depth.filter(|d| {
        d.valid > 0
            && d.median.is_finite()
            && d.std <= cfg.depth_std_max_m
            && d.median < cfg.depth_clip_m
    });
    let why_no_depth = match inputs.depth {
        None => "no fresh depth".to_string(),
        Some(d) if d.valid == 0 || !d.median.is_finite() => "no valid depth pixels".to_string(),
        Some(d) if d.median >= cfg.depth_clip_m => format!(
            "fresh depth {:.2} m is clipped (>= {:.2} m)",
            d.median, cfg.depth_clip_m
        ),
        Some(d) => format!(
            "fresh depth unreliable (std {:.2} m > {:.2} m)",
            d.std, cfg.depth_std_max_m
        ),
    };
    let recent = inputs
        .target_age_steps
        .is_none_or(|age| age <= cfg.projected_max_age_steps);
    let (mode, geometric, geo_detail) = match (reliable, inputs.projected_dist_m) {
        (Some(d), _) => {
            let pass = d.median <= cfg.depth_pass_m;
            (
                GeometricMode::Depth,
                pass,
                format!(
                    "fresh depth {:.2} m {} {:.2} m (std {:.2} m)",
                    d.median,
                    cmp(pass),
                    cfg.depth_pass_m,
                    d.std
                ),
            )
        }
        (None, Some(p)) if recent => {
            let pass = p <= cfg.projected_target_pass_m;
            (
                GeometricMode::Projected,
                pass,
                format!(
                    "{why_no_depth}; projected target {:.2} m {} {:.2} m",
                    p,
                    cmp(pass),
                    cfg.projected_target_pass_m
                ),
            )
        }
        (None, Some(_)) => (
            GeometricMode::Unavailable,
            false,
            format!(
                "{why_no_depth}; the target was last seen {} steps ago (> {}), its projection is no evidence",
                inputs.target_age_steps.unwrap_or(0),
                cfg.projected_max_age_steps
            ),
        ),
        (None, None) => (
            GeometricMode::Unavailable,
            false,
            format!("{why_no_depth} and no projected target"),
        ),
    };
    let (reason, detail) = if !inputs.semantic {
        ("stop_semantic_failed", inputs.semantic_detail.clone())
    } else if !geometric {
        ("stop_geometric_failed", geo_detail)
    } else if !inputs.progress {
        ("stop_progress_failed", inputs.progress_detail.clone())
    } else {
        ("ok", geo_detail)
    };
    StopChecks {
        semantic: inputs.semantic,
        geometric,
        progress: inputs.progress,
        mode,
        depth_median_m: inputs.depth.map(|d| d.median),
        depth_std_m: inputs.depth.map(|d| d.std),
        projected_dist_m: inputs.projected_dist_m,
        accepted: inputs.semantic && geometric && inputs.progress,
        note: None,
        reason: reason.to_string(),
        detail,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn inputs(depth: Option<(f64, f64)>, projected: Option<f64>) -> StopInputs {
        StopInputs {
            semantic: true,
            semantic_detail: String::new(),
            depth: depth.map(|(median, std)| DepthStats {
                median,
                std,
                valid: 25,
            }),
            projected_dist_m: projected,
            target_age_steps: Some(3),
            progress: true,
            progress_detail: String::new(),
        }
    }

    #[test]
    fn far_fresh_depth_rejects_even_when_the_projected_target_is_close() {
        // The paper's OVON 1297 case: depth 4.65 m, projected target 0.40 m.
        let c = evaluate_stop(
            &inputs(Some((4.65, 0.05)), Some(0.40)),
            &StopConfig::default(),
        );
        assert!(!c.accepted);
        assert_eq!(c.mode, GeometricMode::Depth);
        assert_eq!(c.reason, "stop_geometric_failed");
    }

    #[test]
    fn depth_passes_at_the_threshold_and_fails_just_beyond() {
        let cfg = StopConfig::default();
        assert!(evaluate_stop(&inputs(Some((2.5, 0.1)), None), &cfg).accepted);
        assert!(!evaluate_stop(&inputs(Some((2.51, 0.1)), None), &cfg).accepted);
    }

    #[test]
    fn unreliable_depth_falls_back_to_the_projected_target() {
        let cfg = StopConfig::default();
        let c = evaluate_stop(&inputs(Some((1.0, 0.8)), Some(0.9)), &cfg);
        assert_eq!(c.mode, GeometricMode::Projected);
        assert!(c.accepted);
        let c = evaluate_stop(&inputs(None, Some(1.2)), &cfg);
        assert_eq!(c.mode, GeometricMode::Projected);
        assert!(!c.accepted);
    }

    #[test]
    fn no_geometry_at_all_rejects() {
        let c = evaluate_stop(&inputs(None, None), &StopConfig::default());
        assert_eq!(c.mode, GeometricMode::Unavailable);
        assert!(!c.accepted);
    }

    #[test]
    fn semantic_and_progress_failures_are_reported_first_and_last() {
        let cfg = StopConfig::default();
        let mut i = inputs(Some((1.0, 0.1)), None);
        i.semantic = false;
        assert_eq!(evaluate_stop(&i, &cfg).reason, "stop_semantic_failed");
        let mut i = inputs(Some((1.0, 0.1)), None);
        i.progress = false;
        assert_eq!(evaluate_stop(&i, &cfg).reason, "stop_progress_failed");
    }

    #[test]
    fn clipped_depth_is_no_evidence_and_falls_back_to_a_recent_projection() {
        let cfg = StopConfig::default();
        // 4.95 m is the far plane: not "the object is 4.95 m away".
        let c = evaluate_stop(&inputs(Some((4.95, 0.0)), Some(0.6)), &cfg);
        assert_eq!(c.mode, GeometricMode::Projected);
        assert!(c.accepted, "{}", c.detail);
        assert!(c.detail.contains("clipped"), "{}", c.detail);
        let c = evaluate_stop(&inputs(Some((4.94, 0.0)), Some(0.6)), &cfg);
        assert_eq!(c.mode, GeometricMode::Depth);
        assert!(!c.accepted);
    }

    #[test]
    fn an_old_projection_is_not_evidence() {
        let cfg = StopConfig::default();
        let mut i = inputs(None, Some(0.5));
        i.target_age_steps = Some(150);
        assert!(evaluate_stop(&i, &cfg).accepted);
        i.target_age_steps = Some(151);
        let c = evaluate_stop(&i, &cfg);
        assert!(!c.accepted);
        assert_eq!(c.mode, GeometricMode::Unavailable);
        assert!(c.detail.contains("151 steps ago"), "{}", c.detail);
    }

    #[test]
    fn the_rejection_names_the_measured_value_and_the_threshold() {
        let c = evaluate_stop(&inputs(Some((4.6, 0.02)), None), &StopConfig::default());
        assert_eq!(c.detail, "fresh depth 4.60 m > 2.50 m (std 0.02 m)");
        let c = evaluate_stop(&inputs(None, Some(1.4)), &StopConfig::default());
        assert_eq!(c.detail, "no fresh depth; projected target 1.40 m > 1.00 m");
    }
}
