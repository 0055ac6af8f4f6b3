fn main() -> std::process::ExitCode {
    harnessvln::cli::main()
}
