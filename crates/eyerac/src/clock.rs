//! The host clock every component stamps and ages messages by.

use std::time::{SystemTime, UNIX_EPOCH};

/// Host Unix time in seconds.
pub fn host_now() -> f64 {
    SystemTime::now().duration_since(UNIX_EPOCH).map(|d| d.as_secs_f64()).unwrap_or(0.0)
}
