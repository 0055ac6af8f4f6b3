//! F_progress for instruction following: may the route end here?

use crate::memory::{TodoItem, TodoStatus};

/// The route may end when every segment but the final one is settled (completed, or given
/// up as blocked with a reason recorded in progress memory) and the final one is not given
/// up. Returns the verdict and a detail for the stop record.
pub fn route_progress(items: &[TodoItem]) -> (bool, String) {
    let open: Vec<&TodoItem> = items
        .iter()
        .filter(|t| matches!(t.status, TodoStatus::Pending | TodoStatus::Active))
        .collect();
    match items.last() {
        None => (true, "no route TODOs recorded".to_string()),
        Some(last) if last.status == TodoStatus::Blocked => (
            false,
            format!(
                "the final route segment {} was given up: {}",
                last.todo_id,
                last.reason.as_deref().unwrap_or("")
            ),
        ),
        Some(last) if open.is_empty() || (open.len() == 1 && open[0].todo_id == last.todo_id) => {
            (true, "final route segment".to_string())
        }
        Some(_) => (
            false,
            format!(
                "{} route segments still open: {}",
                open.len(),
                open.iter()
                    .map(|t| t.todo_id.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        ),
    }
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
    fn an_open_middle_segment_refuses_with_its_id() {
        let items = [
            item("todo-1", Completed),
            item("todo-2", Pending),
            item("todo-3", Active),
        ];
        let (ok, detail) = route_progress(&items);
        assert!(!ok);
        assert_eq!(detail, "2 route segments still open: todo-2, todo-3");
        // The one open segment must be the final one, not any one.
        let items = [item("todo-1", Active), item("todo-2", Completed)];
        assert!(!route_progress(&items).0);
    }

    #[test]
    fn the_final_segment_cannot_be_given_up() {
        let items = [item("todo-1", Completed), item("todo-2", Blocked)];
        let (ok, detail) = route_progress(&items);
        assert!(!ok);
        assert!(
            detail.contains("todo-2 was given up: no free space"),
            "{detail}"
        );
    }
}
