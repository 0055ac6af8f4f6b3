use std::cell::{Cell, RefCell};
use std::io::Write;
use std::rc::Rc;
use std::time::{Duration, Instant};

use rhai::{Dynamic, Engine, Position};
use serde::{Deserialize, Serialize};

/// Explicit limits so a runaway script ends its decision with an error instead of
/// hanging or eating the machine.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, schemars::JsonSchema, PartialEq)]
#[serde(default, deny_unknown_fields)]
pub struct ScriptLimits {
    pub max_operations_per_decision: u64,
    pub max_call_levels: usize,
    pub max_string_size: usize,
    pub max_array_size: usize,
    pub max_map_size: usize,
    pub max_expr_depth: usize,
    /// Wall-clock seconds one script call (a decision, a tool body) may take.
    pub max_seconds_per_call: f64,
}

impl Default for ScriptLimits {
    fn default() -> Self {
        Self {
            max_operations_per_decision: 2_000_000,
            max_call_levels: 48,
            max_string_size: 1 << 20,
            max_array_size: 100_000,
            max_map_size: 10_000,
            max_expr_depth: 128,
            max_seconds_per_call: crate::limits::SCRIPT_CALL_SECONDS,
        }
    }
}

/// The one engine factory. Rhai has no file, network or process access unless a package
/// adds it; we add none, and `eval` is disabled so scripts cannot compile code at run time.
pub fn new_engine(limits: &ScriptLimits) -> Engine {
    let mut engine = Engine::new();
    engine
        .set_max_operations(limits.max_operations_per_decision)
        .set_max_call_levels(limits.max_call_levels)
        .set_max_string_size(limits.max_string_size)
        .set_max_array_size(limits.max_array_size)
        .set_max_map_size(limits.max_map_size)
        .set_max_expr_depths(limits.max_expr_depth, limits.max_expr_depth)
        .disable_symbol("eval");
    // Scripts may not import files: every script the engine runs is named in the ScriptSet.
    engine.set_module_resolver(rhai::module_resolvers::DummyModuleResolver::new());
    track_positions(&mut engine);
    time_limit(&mut engine, limits.max_seconds_per_call);
    bounded_output(&mut engine, crate::limits::SCRIPT_OUTPUT_BYTES);
    engine
}

/// The clock is read once per this many operations (reading it costs ~25 ns).
const CLOCK_EVERY_OPS: u64 = 64;

/// What a script that ran past its time limit is told; the error's message.
pub fn time_limit_message(seconds: f64) -> String {
    format!("script ran past its {seconds} s time limit")
}

thread_local! {
    /// Time spent in engine work a script waits on (planner calls, tool runs), which the
    /// script time limit does not count.
    static OUTSIDE_SCRIPT: Cell<Duration> = const { Cell::new(Duration::ZERO) };
}

/// Run `f`, engine work a script call waits on (an MLLM call, a navigation, a prompt flow
/// with its own limit), outside the calling script's time limit.
pub fn outside_script<T>(f: impl FnOnce() -> T) -> T {
    let started = Instant::now();
    let out = f();
    OUTSIDE_SCRIPT.with(|o| o.set(o.get() + started.elapsed()));
    out
}

fn outside_so_far() -> Duration {
    OUTSIDE_SCRIPT.with(Cell::get)
}

/// A wall-clock deadline per script call on the script's own time (what it spent waiting
/// on the engine through [`outside_script`] aside). Rhai counts operations from 1 in every
/// call, so the first operation starts the clock; a later check past the limit terminates
/// the call (`ErrorTerminated`, reported as `time_limit`).
fn time_limit(engine: &mut Engine, seconds: f64) {
    let limit = if seconds.is_finite() && seconds > 0.0 {
        Duration::from_secs_f64(seconds.min(86_400.0))
    } else {
        Duration::from_secs_f64(crate::limits::SCRIPT_CALL_SECONDS)
    };
    let shown = limit.as_secs_f64();
    let started = Cell::new((Instant::now(), outside_so_far()));
    engine.on_progress(move |ops| {
        if ops == 1 {
            started.set((Instant::now(), outside_so_far()));
            return None;
        }
        if ops % CLOCK_EVERY_OPS != 0 {
            return None;
        }
        let (at, outside_then) = started.get();
        let waited = outside_so_far().saturating_sub(outside_then);
        if at.elapsed().saturating_sub(waited) <= limit {
            return None;
        }
        Some(Dynamic::from(time_limit_message(shown)))
    });
}

/// `print` and `debug` go to stderr, at most `budget` bytes per engine: a line is cut to
/// what is left, then one marker says later output is dropped.
fn bounded_output(engine: &mut Engine, budget: usize) {
    let left = Rc::new(Cell::new(budget));
    let emit = move |text: &str, left: &Cell<usize>| {
        let remaining = left.get();
        if remaining == 0 {
            return;
        }
        let mut stderr = std::io::stderr().lock();
        if text.len() < remaining {
            let _ = writeln!(stderr, "{text}");
            left.set(remaining - text.len() - 1);
        } else {
            let mut cut = remaining;
            while !text.is_char_boundary(cut) {
                cut -= 1;
            }
            let _ = writeln!(
                stderr,
                "{}\n[script output past {budget} bytes dropped]",
                &text[..cut]
            );
            left.set(0);
        }
    };
    let print_left = left.clone();
    engine.on_print(move |text| emit(text, &print_left));
    engine.on_debug(move |text, source, pos| {
        let line = match (source, pos.line()) {
            (Some(src), Some(l)) => format!("{src}:{l}: {text}"),
            (None, Some(l)) => format!("line {l}: {text}"),
            _ => text.to_string(),
        };
        emit(&line, &left)
    });
}

thread_local! {
    /// Source and position of the last statement or expression the engine stepped on.
    static LAST_POSITION: RefCell<(String, Position)> = const { RefCell::new((String::new(), Position::NONE)) };
}

/// Where the engine was last (None before any step). Limit errors lose their position at
/// function boundaries, so `describe_eval_error` reports this instead.
pub fn last_position() -> Option<(String, Position)> {
    LAST_POSITION.with(|l| {
        let l = l.borrow();
        (!l.1.is_none()).then(|| l.clone())
    })
}

/// Rhai's step hook (the debugger interface) records every position it passes; it never
/// pauses or changes execution.
#[allow(deprecated)] // "volatile", not deprecated; rhai is pinned in Cargo.toml
fn track_positions(engine: &mut Engine) {
    engine.register_debugger(
        |_, debugger| debugger,
        |_, event, _, source, pos| {
            // Only steps: function-exit events carry the end of the function body.
            if matches!(event, rhai::debugger::DebuggerEvent::Step) && !pos.is_none() {
                LAST_POSITION.with(|l| {
                    let mut l = l.borrow_mut();
                    let source = source.unwrap_or("");
                    if l.0 != source {
                        l.0 = source.to_string();
                    }
                    l.1 = pos;
                });
            }
            Ok(rhai::debugger::DebuggerCommand::StepInto)
        },
    );
}
