//! Command-line interface.

pub fn main() -> std::process::ExitCode {
    std::process::ExitCode::SUCCESS
}

pub mod eval_cmd;
