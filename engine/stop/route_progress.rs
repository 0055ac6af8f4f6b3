//! F_progress for instruction following: may the route end here?

use crate::memory::{TodoItem, TodoStatus};

/// F_progress of the route (paper section 3.4): the current evidence must support the final
/// segment — the one the stop is about — so the final segment must not have been given up.
/// Middle segments still open do not refuse the stop (the paper's prompt and ours: pending
/// TODOs do not prevent a stop request); they become a note on the accepted stop.
/// Returns the verdict, a detail for the stop record and the note.
pub fn route_progress(items: &[TodoItem]) -> (bool, String, Option<String>) {
    let Some(last) = items.last() else {
        return (true, "no route TODOs recorded".to_string(), None);
    };
    if last.status == TodoStatus::Blocked {
        return (
            false,
            format!(
                "the final route segment {} was given up: {}",
                last.todo_id,
                last.reason.as_deref().unwrap_or("")
            ),
            None,
        );
    }
    let pending: Vec<&str> = items[..items.len() - 1]
        .iter()
        .filter(|t| matches!(t.status, TodoStatus::Pending | TodoStatus::Active))
        .map(|t| t.todo_id.as_str())
        .collect();
    let note = (!pending.is_empty()).then(|| {
        format!(
            "{} middle route segment(s) still pending: {}",
            pending.len(),
            pending.join(", ")
        )
    });
    (true, format!("final route segment {}", last.todo_id), note)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn item(id: &str, status: TodoStatus) -> TodoItem {
        TodoItem {
            todo_id: id.into(),
            text: format!("segment {id}"),
            status,
            result: None,
            evidence_ids: Vec::new(),
            reason: (status == TodoStatus::Blocked).then(|| "no free space".to_string()),
            kind: "route".into(),
        }
    }

    use TodoStatus::{Active, Blocked, Completed, Pending};

    #[test]
    fn the_final_segment_may_be_the_open_one() {
        let items = [item("todo-1", Completed), item("todo-2", Active)];
        assert!(route_progress(&items).0);
        assert!(route_progress(&[item("todo-1", Completed)]).0);
    }

    #[test]
    fn a_given_up_middle_segment_is_settled() {
        let items = [item("todo-1", Blocked), item("todo-2", Active)];
        assert!(route_progress(&items).0);
    }

    #[test]
    fn an_open_middle_segment_is_a_note_not_a_refusal() {
        let items = [
            item("todo-1", Completed),
            item("todo-2", Pending),
            item("todo-3", Active),
        ];
        let (ok, detail, note) = route_progress(&items);
        assert!(ok);
        assert_eq!(detail, "final route segment todo-3");
        assert_eq!(
            note.as_deref(),
            Some("1 middle route segment(s) still pending: todo-2")
        );
        let items = [item("todo-1", Active), item("todo-2", Completed)];
        let (ok, _, note) = route_progress(&items);
        assert!(ok);
        assert!(note.is_some_and(|n| n.contains("todo-1")));
        // Settled middle segments leave no note.
        assert_eq!(
            route_progress(&[item("todo-1", Blocked), item("todo-2", Active)]).2,
            None
        );
    }

    #[test]
    fn the_final_segment_cannot_be_given_up() {
        let items = [item("todo-1", Completed), item("todo-2", Blocked)];
        let (ok, detail, _) = route_progress(&items);
        assert!(!ok);
        assert!(
            detail.contains("todo-2 was given up: no free space"),
            "{detail}"
        );
    }
}
