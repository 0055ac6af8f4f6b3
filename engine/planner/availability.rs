//! When to give up on the planner endpoint. A call that fails for good (401, 403, 404, no
//! key: `CallRecord::final_failure`) makes the planner unavailable at once; other failures
//! (connection refused, timeouts, 5xx after the client's retries, unusable bodies) after
//! `max_consecutive` failed calls in a row. A call that got a reply, even one that did not
//! parse, proves the endpoint alive and resets the count.

use super::call::{CallOutcome, CallRecord};
use serde::Serialize;

/// The default number of failed calls in a row before the episode ends.
pub const DEFAULT_MAX_CONSECUTIVE_FAILURES: u32 = 3;

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Availability {
    max_consecutive: u32,
    consecutive: u32,
}

/// Why the planner was given up on; recorded in events.jsonl and metrics.json.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Unavailable {
    /// The last call's error.
    pub error: String,
    /// Failed calls in a row, the last included.
    pub failed_calls: u32,
    /// The last failure was final (no count was waited for).
    pub final_failure: bool,
}

impl Availability {
    /// `max_consecutive` below 1 is taken as 1.
    pub fn new(max_consecutive: u32) -> Self {
        Self {
            max_consecutive: max_consecutive.max(1),
            consecutive: 0,
        }
    }

    pub fn failed_in_a_row(&self) -> u32 {
        self.consecutive
    }

    /// Counts one call; returns the verdict once the planner is to be given up on.
    pub fn observe(&mut self, record: &CallRecord) -> Option<Unavailable> {
        if record.outcome == CallOutcome::Ok {
            self.consecutive = 0;
            return None;
        }
        self.consecutive = self.consecutive.saturating_add(1);
        if !record.final_failure && self.consecutive < self.max_consecutive {
            return None;
        }
        Some(Unavailable {
            error: record
                .error
                .clone()
                .unwrap_or_else(|| format!("call failed ({:?})", record.outcome)),
            failed_calls: self.consecutive,
            final_failure: record.final_failure,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::{ChatRequest, ContentPart, Role, RoleTable};

    fn record(outcome: CallOutcome, final_failure: bool) -> CallRecord {
        let req = ChatRequest::new(
            Role::Plan,
            RoleTable::default().plan,
            "s",
            vec![ContentPart::Text { text: "t".into() }],
        );
        let mut r = CallRecord::start("h".into(), &req, "m", 1);
        r.outcome = outcome;
        r.final_failure = final_failure;
        r.error = (outcome != CallOutcome::Ok).then(|| format!("{outcome:?} error"));
        r
    }

    #[test]
    fn transient_failures_end_it_after_n_in_a_row() {
        let mut a = Availability::new(3);
        assert_eq!(a.observe(&record(CallOutcome::Timeout, false)), None);
        assert_eq!(a.observe(&record(CallOutcome::ConnectError, false)), None);
        let verdict = a.observe(&record(CallOutcome::HttpError, false));
        assert_eq!(
            verdict,
            Some(Unavailable {
                error: "HttpError error".into(),
                failed_calls: 3,
                final_failure: false
            })
        );
    }

    #[test]
    fn a_reply_resets_the_count() {
        let mut a = Availability::new(2);
        assert_eq!(a.observe(&record(CallOutcome::Timeout, false)), None);
        assert_eq!(a.observe(&record(CallOutcome::Ok, false)), None);
        assert_eq!(a.failed_in_a_row(), 0);
        assert_eq!(a.observe(&record(CallOutcome::BodyError, false)), None);
        assert!(
            a.observe(&record(CallOutcome::BadResponse, false))
                .is_some()
        );
    }

    #[test]
    fn a_final_failure_ends_it_at_once() {
        let mut a = Availability::new(3);
        let v = a
            .observe(&record(CallOutcome::HttpError, true))
            .expect("final");
        assert!(v.final_failure);
        assert_eq!(v.failed_calls, 1);
        assert_eq!(
            Availability::new(0).observe(&record(CallOutcome::Timeout, false)),
            Some(Unavailable {
                error: "Timeout error".into(),
                failed_calls: 1,
                final_failure: false
            }),
            "0 is taken as 1"
        );
    }
}
