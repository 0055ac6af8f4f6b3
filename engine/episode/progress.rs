use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use crate::harness::Harness;

/// Per-step progress on stderr: steps against the budget, the decision, the tool and the
/// evaluator's goal distance (a diagnostic, never shown to the agent).
pub struct Progress {
    bar: Option<ProgressBar>,
}

impl Progress {
    pub fn new(max_steps: u32, quiet: bool) -> Self {
        if quiet {
            return Self { bar: None };
        }
        let bar =
            ProgressBar::with_draw_target(Some(max_steps as u64), ProgressDrawTarget::stderr());
        let style =
            ProgressStyle::with_template("{elapsed_precise} [{bar:30}] {pos}/{len} steps  {msg}")
                .unwrap_or_else(|_| ProgressStyle::default_bar())
                .progress_chars("=> ");
        bar.set_style(style);
        Self { bar: Some(bar) }
    }

    pub fn update(&mut self, h: &Harness, goal_distance_m: f64) {
        let Some(bar) = &self.bar else { return };
        bar.set_position(h.steps() as u64);
        let line = h.last_line();
        let tool = line.and_then(|l| l.tool.as_deref()).unwrap_or("-");
        let status = line
            .and_then(|l| l.feedback.as_ref())
            .map(|f| f.status.as_str())
            .unwrap_or("-");
        bar.set_message(format!(
            "decision {} {tool}:{status}  goal {goal_distance_m:.2} m (diagnostic)",
            h.decision()
        ));
        // Without a terminal, indicatif draws nothing; keep a plain log line every 10 decisions.
        if bar.is_hidden() && h.decision().is_multiple_of(10) {
            eprintln!(
                "  step {}/{} decision {} {tool}:{status} goal {goal_distance_m:.2} m",
                h.steps(),
                h.max_steps(),
                h.decision()
            );
        }
    }

    pub fn note(&self, text: &str) {
        let text = crate::record::names::terminal_text(text);
        let text = text.as_ref();
        match &self.bar {
            // A hidden bar (stderr not a terminal) drops println; notes such as script
            // reload errors must still reach stderr.
            Some(bar) if !bar.is_hidden() => bar.println(text),
            _ => eprintln!("{text}"),
        }
    }

    pub fn finish(&mut self) {
        if let Some(bar) = self.bar.take() {
            bar.finish_and_clear();
        }
    }
}
