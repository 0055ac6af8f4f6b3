/// Stable string ids (`ob-000001`, `ev-000001`, `todo-1`, `pl-0001`, `en-0001`).
/// Counters only grow, so an id never names two things in one episode.
#[derive(Debug, Clone, Default)]
pub struct IdGen {
    next: u64,
}

impl IdGen {
    pub fn observation(&mut self) -> String {
        format!("ob-{:06}", self.bump())
    }
    pub fn event(&mut self) -> String {
        format!("ev-{:06}", self.bump())
    }
    pub fn todo(&mut self) -> String {
        format!("todo-{}", self.bump())
    }
    pub fn place(&mut self) -> String {
        format!("pl-{:04}", self.bump())
    }
    pub fn entity(&mut self) -> String {
        format!("en-{:04}", self.bump())
    }
    fn bump(&mut self) -> u64 {
        self.next += 1;
        self.next
    }
}
