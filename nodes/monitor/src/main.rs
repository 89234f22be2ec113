//! dora node: watches any streams wired to it and reports, per input, count,
//! rate, age on arrival (host clock) and invalid images. Progress every few
//! seconds on stderr (the run so far, and the period alone as
//! `monitor-window:`); at stop a JSON report to `MONITOR_REPORT` (if set) and
//! the `EYERAC_SUMMARY` line.

use dora_node_api::DoraNode;
use eyerac::monitor::Monitor;
use eyerac::pupil::clock::host_now;
use eyerac::telemetry::Counters;
use eyerac_node::next_input;

fn main() -> eyre::Result<()> {
    let (_node, mut events) = DoraNode::init_from_env()?;
    let mut monitor = Monitor::default();
    let mut counters = Counters::new("monitor");
    while let Some((id, array)) = next_input(&mut events, &mut counters) {
        monitor.observe(&id, array.as_ref(), host_now());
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
    if let Ok(path) = std::env::var("MONITOR_REPORT") {
        std::fs::write(&path, serde_json::to_string_pretty(&report)?)?;
    }
    println!("{}", counters.summary_line());
    Ok(())
}
