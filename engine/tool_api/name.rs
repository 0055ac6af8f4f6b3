/// The eight built-in tools of the paper's Table 1, then the two that bring pictures into
/// the next plan prompt (`recall`, `show_map`). User tools are named by their files' specs;
/// these names are reserved.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ToolName {
    Observe,
    ObservePanorama,
    RetrieveMemory,
    GroundTarget,
    QueryDepth,
    NavigateTo,
    Backtrack,
    RequestStop,
    Recall,
    ShowMap,
}

impl ToolName {
    pub const ALL: [ToolName; 10] = [
        ToolName::Observe,
        ToolName::ObservePanorama,
        ToolName::RetrieveMemory,
        ToolName::GroundTarget,
        ToolName::QueryDepth,
        ToolName::NavigateTo,
        ToolName::Backtrack,
        ToolName::RequestStop,
        ToolName::Recall,
        ToolName::ShowMap,
    ];

    pub fn as_str(self) -> &'static str {
        match self {
            ToolName::Observe => "observe",
            ToolName::ObservePanorama => "observe_panorama",
            ToolName::RetrieveMemory => "retrieve_memory",
            ToolName::GroundTarget => "ground_target",
            ToolName::QueryDepth => "query_depth",
            ToolName::NavigateTo => "navigate_to",
            ToolName::Backtrack => "backtrack",
            ToolName::RequestStop => "request_stop",
            ToolName::Recall => "recall",
            ToolName::ShowMap => "show_map",
        }
    }

    pub fn parse(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|t| t.as_str() == name)
    }

    /// Whether `name` is this built-in.
    pub fn is(self, name: &str) -> bool {
        self.as_str() == name
    }
}

impl std::fmt::Display for ToolName {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}
