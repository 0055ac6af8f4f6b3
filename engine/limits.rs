//! Every bound on what one run may write and how long its parts may take, named once.
//! README "Limits" documents them; the code that enforces each one cites it from here.

use std::time::Duration;

/// `h.log` text kept per decision; the rest of that decision's logs is cut with a marker.
pub const LOG_BYTES_PER_DECISION: usize = 64 * 1024;

/// `h.log` text kept per run; after it, one marker and later logs are dropped.
pub const LOG_BYTES_PER_RUN: usize = 4 * 1024 * 1024;

/// What one `h.log` call costs beyond its text (the event's JSON wrapper), so a flood of
/// empty logs is bounded too.
pub const LOG_ENTRY_OVERHEAD_BYTES: usize = 40;

/// A user tool's return value, as JSON. Larger is `bad_tool_output` naming the size. Below
/// the scripts' string limit (1 MiB), so a result that passes always reaches the loop.
pub const TOOL_RESULT_BYTES: usize = 256 * 1024;

/// One line of events.jsonl. A longer line has its largest fields emptied (still valid
/// JSON) and says so in a `truncated` field.
pub const EVENT_LINE_BYTES: usize = 1024 * 1024;

/// A user tool call's wall-clock limit when its SPEC sets no `timeout_s`.
pub const DEFAULT_TOOL_TIMEOUT: Duration = Duration::from_secs(30);

/// The largest `timeout_s` a SPEC may ask for.
pub const MAX_TOOL_TIMEOUT: Duration = Duration::from_secs(3600);

/// `harnessvln run`'s wall-clock limit for one episode when `--timeout` is not given.
pub const DEFAULT_RUN_TIMEOUT: Duration = Duration::from_secs(3600);

/// Wall-clock limit on one Rhai script call (a planner decision, a tool body): a script the
/// operation and size limits let run slowly (each operation copying a large value) ends as
/// `script_error` instead of running until `--timeout`.
pub const SCRIPT_CALL_SECONDS: f64 = 10.0;

/// Script `print`/`debug` text kept per engine (per run); each line is cut to what is left
/// and after it one marker is written and later output dropped.
pub const SCRIPT_OUTPUT_BYTES: usize = 64 * 1024;

/// One frame (`frames/*.jpg`, a dashboard PNG) that `report` embeds in a viewer. A larger
/// file is not read; the viewer notes it. Recorded frames are tens of kilobytes.
pub const REPORT_FRAME_BYTES: u64 = 32 * 1024 * 1024;

/// One JSON or JSONL file (`events.jsonl`, `results.jsonl`, `metrics.json`, ...) that
/// `report`, `merge`, `compare` or `rescore` reads from a run or eval folder. A larger file
/// is refused naming it, rather than read whole into memory.
pub const RECORD_FILE_BYTES: u64 = 1024 * 1024 * 1024;
