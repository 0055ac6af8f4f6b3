//! Ending a decision: its record becomes one `DecisionLine` in events.jsonl, flushed.

use super::core::{Harness, HarnessError};
use crate::record::{DecisionLine, EventNote, MapCounts};
use crate::tool_api::Feedback;

impl Harness {
    /// Close the decision with the feedback of its call and write its line.
    pub fn finish_decision(&mut self, feedback: Option<Feedback>) -> Result<(), HarnessError> {
        let (decision, record) = self.next_decision();
        let frame = record
            .observation_ids
            .first()
            .or(self.views.latest().first())
            .and_then(|id| self.views.meta(id))
            .and_then(|o| o.frame_file.clone());
        let line = DecisionLine {
            decision,
            step: self.steps(),
            t_s: self.elapsed_s(),
            pose: self.pose(),
            floor: self.map().climbs_steps().then(|| self.floors.number()),
            observation_ids: record.observation_ids,
            frame,
            subgoal: self.active_subgoal_ref(),
            todos: self.progress.snapshot()?,
            graph: self.graph.counts(),
            retrieval: record.retrieval,
            planner: record.planner,
            proposal: record.proposal,
            validation: record.validation,
            tool: record.tool,
            args: record.args,
            feedback,
            stop_checks: record.stop_checks,
            events: record.events,
            todo_updates: record.todo_updates,
            reasoning: record.reasoning,
            executor: self.executor_counters,
            map: MapCounts {
                explored_cells: self.map.explored_cells(),
                frontiers: self.frontiers().len(),
            },
            box_px: record.box_px,
            nav_target: self.targets.nav_target(),
            script_error: record.script_error,
            terminal: self.terminal.is_some(),
            terminal_reason: self.terminal.as_ref().map(|t| t.reason.clone()),
            truncated: None,
        };
        self.write_line(line)
    }

    /// A script error ends the decision; the episode is recorded as failed, not the process.
    pub fn record_script_error(&mut self, message: &str) -> Result<(), HarnessError> {
        self.record.script_error = Some(message.to_string());
        self.end_for(
            "script_error",
            EventNote::new("script_error").detail(message),
        )
    }

    /// Ends the episode for a reason outside the agent (a script error, an unavailable
    /// planner): `note` goes into this decision's line, which is written now.
    pub fn end_for(&mut self, reason: &str, note: EventNote) -> Result<(), HarnessError> {
        self.record.note(note);
        self.terminal = Some(super::core::Terminal {
            stopped: false,
            reason: reason.into(),
        });
        self.finish_decision(None)
    }

    pub(super) fn write_line(&mut self, line: DecisionLine) -> Result<(), HarnessError> {
        if let Some(log) = self.events_log.as_mut() {
            log.append(&line)?;
        }
        self.last_line = Some(line);
        Ok(())
    }

    fn next_decision(&mut self) -> (u32, super::decision_record::DecisionRecord) {
        self.decision += 1;
        (self.decision, std::mem::take(&mut self.record))
    }
}
