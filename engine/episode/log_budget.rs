//! The bound on `h.log`: so much text per decision and per run (crate::limits), the cut
//! marked where it happens, so a script that logs in a loop cannot fill the disk.

use crate::limits::{LOG_BYTES_PER_DECISION, LOG_BYTES_PER_RUN, LOG_ENTRY_OVERHEAD_BYTES};

/// What a script has logged so far.
#[derive(Debug, Default)]
pub struct LogBudget {
    decision: u32,
    decision_bytes: usize,
    decision_full: bool,
    run_bytes: usize,
    run_full: bool,
}

impl LogBudget {
    /// The text to record for one `h.log(text)` during `decision` (the harness's decision
    /// counter), cut to what is left with a marker; None once the budget is spent.
    pub fn admit(&mut self, decision: u32, text: &str) -> Option<String> {
        if decision != self.decision {
            self.decision = decision;
            self.decision_bytes = 0;
            self.decision_full = false;
        }
        if self.run_full || self.decision_full {
            return None;
        }
        let cost = text.len() + LOG_ENTRY_OVERHEAD_BYTES;
        let run_left = LOG_BYTES_PER_RUN.saturating_sub(self.run_bytes);
        let decision_left = LOG_BYTES_PER_DECISION.saturating_sub(self.decision_bytes);
        if cost <= run_left.min(decision_left) {
            self.decision_bytes += cost;
            self.run_bytes += cost;
            return Some(text.to_string());
        }
        let marker = if run_left <= decision_left {
            self.run_full = true;
            format!(
                " ...[h.log truncated: the run's logs reached {LOG_BYTES_PER_RUN} bytes; later logs are dropped]"
            )
        } else {
            self.decision_full = true;
            format!(
                " ...[h.log truncated: this decision's logs reached {LOG_BYTES_PER_DECISION} bytes; its later logs are dropped]"
            )
        };
        let keep = run_left
            .min(decision_left)
            .saturating_sub(LOG_ENTRY_OVERHEAD_BYTES + marker.len());
        let mut cut = keep.min(text.len());
        while !text.is_char_boundary(cut) {
            cut -= 1;
        }
        let kept = format!("{}{marker}", &text[..cut]);
        self.decision_bytes += kept.len() + LOG_ENTRY_OVERHEAD_BYTES;
        self.run_bytes += kept.len() + LOG_ENTRY_OVERHEAD_BYTES;
        Some(kept)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_decision_keeps_its_share_then_one_marker() {
        let mut b = LogBudget::default();
        let big = "é".repeat(LOG_BYTES_PER_DECISION); // two bytes a char: the cut must not split one
        let kept = b.admit(1, &big).unwrap();
        assert!(kept.len() <= LOG_BYTES_PER_DECISION, "{}", kept.len());
        assert!(
            kept.ends_with("its later logs are dropped]"),
            "{}",
            &kept[kept.len() - 80..]
        );
        assert_eq!(b.admit(1, "more"), None);
        // The next decision starts afresh.
        assert_eq!(b.admit(2, "hello").as_deref(), Some("hello"));
    }

    #[test]
    fn the_run_total_is_bounded_too() {
        let mut b = LogBudget::default();
        let chunk = "x".repeat(LOG_BYTES_PER_DECISION / 2);
        let mut total = 0;
        let mut markers = 0;
        for decision in 0..1000 {
            for _ in 0..4 {
                if let Some(t) = b.admit(decision, &chunk) {
                    total += t.len() + LOG_ENTRY_OVERHEAD_BYTES;
                    markers += usize::from(t.contains("the run's logs reached"));
                }
            }
        }
        // The final marker may pass the total by its own length.
        assert!(total <= LOG_BYTES_PER_RUN + 200, "{total}");
        assert_eq!(markers, 1);
        // Empty logs cost their overhead, so a flood of them is bounded as well.
        let mut b = LogBudget::default();
        let kept = (0..1_000_000).filter(|_| b.admit(1, "").is_some()).count();
        assert!(
            kept <= LOG_BYTES_PER_DECISION / LOG_ENTRY_OVERHEAD_BYTES + 1,
            "{kept}"
        );
    }
}
