//! dora node: watches any streams wired to it and reports, per input, count,
//! rate, age on arrival (host clock) and invalid images. Every few seconds
//! the run so far, and the period alone as `monitor-window:`, on stderr; at
//! stop a JSON report to `MONITOR_REPORT` (if set), what became of each look
//! (its `selection`, `match_result`, `goal` and `goal_status` inputs) in a
//! few readable lines to `MONITOR_LOOKS` (if set) and stderr, and the
//! `EYERAC_SUMMARY` line. Logic in `eyerac::monitor` (its `Component`).

use eyerac::monitor::{MonitorComponent, ReportPaths};

fn main() -> eyre::Result<()> {
    let about = "Watches the streams wired to it: rates, ages, and what became of each look";
    let given = eyerac_node::args::from_process(env!("CARGO_PKG_NAME"), about, &ReportPaths::settings());
    eyerac_node::run(MonitorComponent::new(ReportPaths::from_settings(given)))
}
