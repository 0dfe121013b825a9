//! Warnings of one command: collected while it runs, added to its JSON as `"warnings"`, and
//! printed on standard error only when it succeeds (on failure the error line is all).

use std::fmt::Display;
use std::sync::Mutex;

static WARNINGS: Mutex<Vec<String>> = Mutex::new(Vec::new());

fn collected() -> std::sync::MutexGuard<'static, Vec<String>> {
    // A panic elsewhere cannot leave the list half-written: pushes are atomic.
    WARNINGS.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// Records a warning, once however often it is given.
pub fn warn(warning: impl Display) {
    let text = warning.to_string();
    let mut all = collected();
    if !all.contains(&text) {
        all.push(text);
    }
}

/// The warnings so far.
pub fn all() -> Vec<String> {
    collected().clone()
}
