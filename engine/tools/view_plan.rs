//! Which views a `novel` observation takes, and in what order. The forward view always; a
//! side view (left, behind, right) when the agent's map says its wedge still holds space no
//! observation frame has shown (`config.observe.novel_min_cells` and `novel_min_fraction`),
//! or a remembered target lies in it, so a skipped view is one that would show nothing new.
//! At a pose already observed (the planner asks to look again) the views the current set
//! lacks are taken and join it; when it lacks none, all four are taken again, so looking
//! never becomes free. The views are visited in the fewest turns and the agent stays facing
//! the last one: the next navigation turns where it needs to, and those turns count as
//! navigation. Every view taken pays its turns.

use crate::geometry::{ViewNovelty, in_view, view_novelty};
use crate::harness::Harness;
use crate::state::{Pose2, ViewLabel, normalize_angle};

/// One view to take: its label, and the turns from the previous heading (positive = left).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PlannedView {
    pub label: ViewLabel,
    pub turns: i32,
}

/// What the map said about a side view, and whether it is taken.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SideView {
    pub label: ViewLabel,
    pub novelty: ViewNovelty,
    pub target_in_view: bool,
    pub taken: bool,
}

/// A `novel` observation: the heading the labels are relative to, the views in the order
/// they are taken, the current views that stay current beside them (a second look here
/// completing the set), and the side views' novelty (empty on a second look).
#[derive(Debug, Clone)]
pub struct NovelPlan {
    pub reference: Pose2,
    pub views: Vec<PlannedView>,
    pub kept: Vec<(ViewLabel, String)>,
    pub sides: Vec<SideView>,
}

impl NovelPlan {
    pub fn turns(&self) -> u32 {
        self.views.iter().map(|v| v.turns.unsigned_abs()).sum()
    }
}

/// Plan a `novel` observation from where the agent stands.
pub fn plan_novel(h: &Harness) -> NovelPlan {
    let sim = &h.cfg().sim;
    let turn_rad = sim.turn_deg.to_radians();
    let circle = ((360.0 / sim.turn_deg).round() as i32).max(1);
    let quarter = (90.0 / sim.turn_deg).round() as i32;
    let revisit = !h.observation_stale();
    let reference = h.reference_pose();
    let candidates = [
        (ViewLabel::Left, 1),
        (ViewLabel::Behind, 2),
        (ViewLabel::Right, 3),
    ];
    let start = (normalize_angle(h.pose().yaw_rad - reference.yaw_rad) / turn_rad).round() as i32;
    if revisit {
        let all: Vec<(ViewLabel, i32)> = [(ViewLabel::Forward, 0)]
            .into_iter()
            .chain(candidates.map(|(label, k)| (label, k * quarter)))
            .collect();
        let kept = current_views(h);
        let missing: Vec<(ViewLabel, i32)> = all
            .iter()
            .copied()
            .filter(|(label, _)| !kept.iter().any(|(l, _)| l == label))
            .collect();
        let (headings, kept) = if missing.is_empty() {
            (all, Vec::new())
        } else {
            (missing, kept)
        };
        return NovelPlan {
            reference,
            views: fewest_turns(start, &headings, circle),
            kept,
            sides: Vec::new(),
        };
    }
    let mut headings = vec![(ViewLabel::Forward, 0)];
    let mut sides = Vec::new();
    for (label, k) in candidates {
        let at = k * quarter;
        let mut camera = reference;
        camera.yaw_rad = normalize_angle(reference.yaw_rad + at as f64 * turn_rad);
        let hfov = sim.hfov_deg.to_radians();
        let novelty = view_novelty(h.coverage(), h.map(), camera, hfov, sim.depth_max_m);
        let target_in_view = remembered_targets(h)
            .into_iter()
            .any(|p| in_view(camera, hfov, sim.depth_max_m, p));
        let observe = &h.cfg().observe;
        let novel = novelty.unseen >= observe.novel_min_cells as usize
            && novelty.unseen_fraction() >= observe.novel_min_fraction;
        let taken = novel || target_in_view;
        sides.push(SideView {
            label,
            novelty,
            target_in_view,
            taken,
        });
        if taken {
            headings.push((label, at));
        }
    }
    NovelPlan {
        reference,
        views: fewest_turns(start, &headings, circle),
        kept: Vec::new(),
        sides,
    }
}

/// The current views by label whose frames are still in memory. A set labelled otherwise
/// (a panorama) counts as complete: nothing is kept and all four are taken.
fn current_views(h: &Harness) -> Vec<(ViewLabel, String)> {
    let labels = [
        ViewLabel::Forward,
        ViewLabel::Left,
        ViewLabel::Behind,
        ViewLabel::Right,
    ];
    let mut out = Vec::new();
    for id in h.views().latest() {
        let Some(meta) = h.views().meta(id) else {
            return labels.iter().map(|l| (*l, String::new())).collect();
        };
        let Some(label) = labels.into_iter().find(|l| l.name() == meta.view) else {
            return labels.iter().map(|l| (*l, String::new())).collect();
        };
        if h.views().frame(id).is_some() {
            out.push((label, id.clone()));
        }
    }
    out
}

/// Where the agent believes a target is: the remembered hypothesis, the last grounding's
/// point and the point the last navigation aimed at.
fn remembered_targets(h: &Harness) -> Vec<[f64; 2]> {
    let mut out = Vec::new();
    out.extend(h.working().target().map(|t| t.position));
    out.extend(h.targets().grounding().and_then(|g| g.projected_xy));
    out.extend(h.targets().nav_requested());
    out
}

/// Visit every heading (in turns from the reference, on a circle of `circle` turns) from
/// `start` in the fewest turns, each leg the short way round (left on a tie). Of equally
/// short orders the first in the given order wins, so forward comes first when the agent
/// faces it.
pub fn fewest_turns(start: i32, headings: &[(ViewLabel, i32)], circle: i32) -> Vec<PlannedView> {
    let leg = |from: i32, to: i32| {
        let d = (to - from).rem_euclid(circle);
        if d * 2 > circle { d - circle } else { d }
    };
    let mut best: Option<(u32, Vec<PlannedView>)> = None;
    for order in permutations(headings.len()) {
        let mut at = start;
        let mut views = Vec::with_capacity(order.len());
        for &i in &order {
            let (label, heading) = headings[i];
            let turns = leg(at, heading);
            at = heading;
            views.push(PlannedView { label, turns });
        }
        let cost: u32 = views.iter().map(|v| v.turns.unsigned_abs()).sum();
        if best.as_ref().is_none_or(|(c, _)| cost < *c) {
            best = Some((cost, views));
        }
    }
    best.map(|(_, v)| v).unwrap_or_default()
}

/// Every order of `0..n`, in lexicographic order (n is at most 4 here).
fn permutations(n: usize) -> Vec<Vec<usize>> {
    if n == 0 {
        return vec![Vec::new()];
    }
    let mut out = Vec::new();
    for rest in permutations(n - 1) {
        for pos in 0..=rest.len() {
            let mut p = rest.clone();
            p.insert(pos, n - 1);
            out.push(p);
        }
    }
    out.sort();
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plan(start: i32, labels: &[(ViewLabel, i32)]) -> (Vec<(ViewLabel, i32)>, u32) {
        let views = fewest_turns(start, labels, 12);
        let cost = views.iter().map(|v| v.turns.unsigned_abs()).sum();
        (views.iter().map(|v| (v.label, v.turns)).collect(), cost)
    }

    const F: (ViewLabel, i32) = (ViewLabel::Forward, 0);
    const L: (ViewLabel, i32) = (ViewLabel::Left, 3);
    const B: (ViewLabel, i32) = (ViewLabel::Behind, 6);
    const R: (ViewLabel, i32) = (ViewLabel::Right, 9);

    #[test]
    fn four_views_cost_nine_turns_without_the_way_back() {
        let (views, cost) = plan(0, &[F, L, B, R]);
        assert_eq!(cost, 9);
        assert_eq!(
            views,
            vec![
                (ViewLabel::Forward, 0),
                (ViewLabel::Left, 3),
                (ViewLabel::Behind, 3),
                (ViewLabel::Right, 3)
            ]
        );
    }

    #[test]
    fn skipped_views_cost_no_turns() {
        assert_eq!(plan(0, &[F]).1, 0);
        assert_eq!(
            plan(0, &[F, R]).0,
            vec![(ViewLabel::Forward, 0), (ViewLabel::Right, -3)]
        );
        // Both sides but not behind: still 9 (forward, left, then across to the right).
        assert_eq!(plan(0, &[F, L, R]).1, 9);
        // Behind and one side: forward, the side, behind.
        assert_eq!(
            plan(0, &[F, B, R]).0,
            vec![
                (ViewLabel::Forward, 0),
                (ViewLabel::Right, -3),
                (ViewLabel::Behind, -3)
            ]
        );
    }

    #[test]
    fn a_second_look_starts_from_where_the_agent_faces() {
        // The agent faces the reference's right after the last sweep: right first.
        let (views, cost) = plan(9, &[F, L, B, R]);
        assert_eq!(cost, 9);
        assert_eq!(views[0], (ViewLabel::Right, 0));
    }

    #[test]
    fn permutations_are_all_orders() {
        let p = permutations(3);
        assert_eq!(p.len(), 6);
        assert_eq!(p[0], vec![0, 1, 2]);
        assert_eq!(p[5], vec![2, 1, 0]);
    }
}
