//! The `aocs` command-line tool.

fn main() -> std::process::ExitCode {
    std::process::ExitCode::from(aocs::cli::main_from(std::env::args_os()))
}
