use serde::Serialize;

/// The task as the agent may know it: no goal coordinates, no object positions.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TaskView {
    /// `objectnav`, `instruction` or `combined`.
    pub kind: String,
    /// ObjectNav / combined: the category to find.
    pub target: Option<String>,
    /// Extra names the task accepts for the target (open vocabulary).
    pub aliases: Vec<String>,
    /// Instruction / combined: the route instruction.
    pub instruction: Option<String>,
}

impl TaskView {
    pub fn is_objectnav(&self) -> bool {
        self.kind == "objectnav"
    }

    /// Whether `query` names the task's target (or one of its aliases), case aside.
    pub fn names_target(&self, query: &str) -> bool {
        let q = query.trim();
        self.target
            .iter()
            .chain(&self.aliases)
            .any(|t| t.trim().eq_ignore_ascii_case(q))
    }

    /// One line for prompts and the dashboard.
    pub fn summary(&self) -> String {
        match (&self.instruction, &self.target) {
            (Some(i), Some(t)) => format!("{i} Then find: {t}."),
            (Some(i), None) => i.clone(),
            (None, Some(t)) => format!("Find a {t}."),
            (None, None) => String::new(),
        }
    }
}
