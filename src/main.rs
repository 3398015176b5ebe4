//! The `solitary` command: a thin layer over the library (see `solitary --help`).

mod cli;

fn main() -> std::process::ExitCode {
    cli::run()
}
