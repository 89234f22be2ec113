//! dora node: watches any streams wired to it and reports, per input, count,
//! rate, age on arrival (host clock) and invalid images. Progress every few
//! seconds on stderr (the run so far, and the period alone as
//! `monitor-window:`); at stop a JSON report to `MONITOR_REPORT` (if set),
//! what became of each look (its `selection`, `match_result`, `goal` and
//! `goal_status` inputs) in a few readable lines to `MONITOR_LOOKS` (if
//! set) and stderr, and the `EYERAC_SUMMARY` line.

use dora_node_api::DoraNode;
use eyerac::monitor::{Looks, Monitor, ReportPaths};
use eyerac::pupil::clock::host_now;
use eyerac::telemetry::Counters;
use eyerac_node::next_input;

fn main() -> eyre::Result<()> {
    let about = "Watches the streams wired to it: rates, ages, and what became of each look";
    let paths = ReportPaths::from_settings(eyerac_node::args::from_process(env!("CARGO_PKG_NAME"), about, &ReportPaths::settings()));
    let (_node, mut events) = DoraNode::init_from_env()?;
    let mut monitor = Monitor::default();
    let mut looks = Looks::default();
    let mut counters = Counters::new("monitor");
    while let Some((id, array)) = next_input(&mut events, &mut counters) {
        let now = host_now();
        monitor.observe(&id, array.as_ref(), now);
        looks.observe(&id, array.as_ref(), now);
        if let Some(line) = counters.progress() {
            // Its own queues' line with it (the soak report tables them).
            eprintln!("{line}");
            eprintln!("monitor: {}", monitor.report());
            // The same period on its own: what `eyerac-eval soak` plots over time.
            eprintln!("monitor-window: {}", monitor.window(host_now()));
        }
    }
    let report = monitor.report();
    eprintln!("monitor: {report}");
    if let Some(path) = &paths.report {
        std::fs::write(path, serde_json::to_string_pretty(&report)?)?;
    }
    let told = looks.summary();
    eprint!("monitor looks:\n{told}");
    if let Some(path) = &paths.looks {
        std::fs::write(path, &told)?;
    }
    println!("{}", counters.summary_line());
    Ok(())
}
