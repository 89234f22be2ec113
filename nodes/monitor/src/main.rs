//! dora node: watches any streams wired to it and reports, per input, count,
//! rate, age on arrival (host clock) and invalid images. Progress every few
//! seconds on stderr; at stop a JSON report to `MONITOR_REPORT` (if set) and
//! the `EYERAC_SUMMARY` line.

use dora_node_api::{DoraNode, Event};
use eyerac::monitor::Monitor;
use eyerac::pupil::clock::host_now;
use eyerac::telemetry::Counters;

fn main() -> eyre::Result<()> {
    let (_node, mut events) = DoraNode::init_from_env()?;
    let mut monitor = Monitor::default();
    let mut counters = Counters::new("monitor");
    while let Some(event) = events.recv() {
        match event {
            Event::Input { id, data, .. } => {
                counters.received(id.as_str());
                monitor.observe(id.as_str(), data.as_array().as_ref(), host_now());
                if counters.progress().is_some() {
                    eprintln!("monitor: {}", monitor.report());
                }
            }
            Event::Stop(_) => break,
            _ => {}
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
