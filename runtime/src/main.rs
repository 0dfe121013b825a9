//! `bikedyn`: bicycle self-stability from the command line.

mod cli;

use std::io::Write;
use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    restore_default_sigpipe();
    // Standard error that cannot be written to has no one to tell: its failures are ignored.
    let mut stderr = std::io::stderr().lock();
    let arguments = match cli::Cli::try_parse() {
        Ok(arguments) => arguments,
        Err(error) => return command_line_error(error),
    };
    match cli::run(arguments).and_then(|()| cli::output::flush()) {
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

/// `--help` and `--version` print as clap writes them; a malformed command line is one
/// `error: …` line on standard error (clap's first paragraph, without its usage notes) and
/// exit status 2.
fn command_line_error(error: clap::Error) -> ExitCode {
    use clap::error::ErrorKind;
    if matches!(
        error.kind(),
        ErrorKind::DisplayHelp | ErrorKind::DisplayVersion | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
    ) {
        error.exit();
    }
    // The first paragraph (e.g. the missing arguments listed under it), on one line.
    let rendered = error.to_string();
    let paragraph: Vec<&str> = rendered.lines().take_while(|line| !line.trim().is_empty()).map(str::trim).collect();
    let message = paragraph.join(" ");
    let _ = writeln!(std::io::stderr(), "error: {}", message.strip_prefix("error: ").unwrap_or(&message));
    ExitCode::from(2)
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
