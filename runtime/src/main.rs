//! `bikedyn`: bicycle self-stability from the command line.

mod cli;

use std::io::Write;
use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    restore_default_sigpipe();
    // Standard error that cannot be written to has no one to tell: its failures are ignored.
    let mut stderr = std::io::stderr().lock();
    match cli::run(cli::Cli::parse()).and_then(|()| cli::output::flush()) {
        Ok(()) => {
            for warning in cli::warnings::all() {
                let _ = writeln!(stderr, "warning: {warning}");
            }
            ExitCode::SUCCESS
        }
        Err(message) => {
            let _ = writeln!(stderr, "error: {message}");
            ExitCode::FAILURE
        }
    }
}

/// Output piped into `head` and closed early ends the program quietly, as for other Unix
/// tools, instead of a panic on the failed write (Rust ignores SIGPIPE by default).
fn restore_default_sigpipe() {
    #[cfg(unix)]
    // SAFETY: called first thing in main, before any other thread exists; SIG_DFL is a valid
    // disposition for SIGPIPE.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}
