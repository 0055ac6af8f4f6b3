//! SR and OSR against the step budget, for the report: which budgets the curve is drawn at,
//! and the family means of the per-episode results `eval::episode_at_budgets` computes.

use crate::eval::AtBudgets;

/// Budgets every `step` up to the cap, the cap itself last.
pub fn budgets(cap: u64) -> Vec<u64> {
    let cap = cap.max(1);
    let step = if cap >= 200 {
        50
    } else {
        cap.div_ceil(4).max(1)
    };
    let mut out: Vec<u64> = (1..).map(|k| k * step).take_while(|&b| b < cap).collect();
    out.push(cap);
    out
}

/// SR and OSR of one family at each budget.
#[derive(Debug, Clone, PartialEq)]
pub struct FamilyCurve {
    pub family: String,
    pub episodes: usize,
    pub sr: Vec<f64>,
    pub osr: Vec<f64>,
}

/// Mean over the episodes of each family (and of all of them, last) at each budget.
pub fn family_curves(episodes: &[(String, AtBudgets)], n_budgets: usize) -> Vec<FamilyCurve> {
    let mut families: Vec<&str> = episodes.iter().map(|(f, _)| f.as_str()).collect();
    families.sort_unstable();
    families.dedup();
    let curve = |name: &str, list: Vec<&AtBudgets>| {
        let n = list.len().max(1) as f64;
        let rate = |pick: fn(&(bool, bool)) -> bool| -> Vec<f64> {
            (0..n_budgets)
                .map(|i| list.iter().filter(|e| e.get(i).is_some_and(pick)).count() as f64 / n)
                .collect()
        };
        FamilyCurve {
            family: name.to_string(),
            episodes: list.len(),
            sr: rate(|x| x.0),
            osr: rate(|x| x.1),
        }
    };
    let mut out: Vec<FamilyCurve> = families
        .iter()
        .map(|f| {
            curve(
                f,
                episodes
                    .iter()
                    .filter(|(g, _)| g == f)
                    .map(|(_, a)| a)
                    .collect(),
            )
        })
        .collect();
    out.push(curve("all", episodes.iter().map(|(_, a)| a).collect()));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn budgets_end_at_the_cap() {
        assert_eq!(
            budgets(500),
            vec![50, 100, 150, 200, 250, 300, 350, 400, 450, 500]
        );
        assert_eq!(budgets(120), vec![30, 60, 90, 120]);
        assert_eq!(budgets(3), vec![1, 2, 3]);
    }
}
