//! `eyerac-eval fuzz`: mutated messages through a running dataflow
//! (tests/dataflows/fuzz.yml): one peer sends `messages` on each of its
//! outputs (every tenth valid) to every typed input of the gaze cursor and
//! matcher operators, the localizer, the OpenArm adapter and the reference
//! arm. Passes where no node fails or panics and each consumer is up at
//! the end, took what was sent and counted its drops. Writes
//! `summary.json` (read by `eyerac-eval faults` for `fuzz_messages`).

use std::collections::BTreeMap;
use std::path::Path;
use std::process::Command;

use eyre::{Context, bail};
use serde::Serialize;

/// The dataflow, and each consumer with its fuzzed inputs.
pub const DATAFLOW: &str = "tests/dataflows/fuzz.yml";
pub const CONSUMERS: [(&str, &[&str]); 5] = [
    ("gaze-cursor", &["world_image", "pictograms", "fixation", "gaze", "robot_camera", "objects", "arm_state", "match_result", "goal_status"]),
    ("matcher", &["selection", "cutout_ahead", "color", "detections"]),
    ("localizer", &["match_result", "depth", "camera_info", "goal_status", "arm_state"]),
    ("arm", &["goal", "cancel", "heartbeat"]),
    ("robot-sim", &["goal", "cancel", "heartbeat"]),
];
/// A consumer must have taken at least this share of what was sent on
/// each input (its queue may drop some under load; all were backpressure).
const MIN_TAKEN_SHARE: f64 = 1.0 / 3.0;

#[derive(Serialize)]
struct Consumer {
    node: String,
    up_at_the_end: bool,
    received: BTreeMap<String, u64>,
    dropped: BTreeMap<String, u64>,
    dropped_total: u64,
    problems: Vec<String>,
}

#[derive(Serialize)]
struct Summary {
    /// Messages the peer sent, over all its outputs.
    messages: u64,
    per_output: u64,
    consumers: Vec<Consumer>,
    drops_counted: u64,
    panics: usize,
    dora_run_succeeded: bool,
    passed: bool,
    command: String,
    commit: String,
}

pub fn run(root: &Path, per_output: usize, out: &Path) -> eyre::Result<()> {
    // 20 ms a tick, then time for the consumers to print their summaries.
    let seconds = (per_output as f64 * 0.02 + 8.0).ceil();
    eprintln!("fuzz: {per_output} mutated messages on each output of {DATAFLOW}, through dora ({seconds:.0} s)");
    let o = Command::new("dora")
        .current_dir(root)
        .arg("run")
        .arg(DATAFLOW)
        .arg("--stop-after")
        .arg(format!("{seconds:.0}s"))
        .env("FUZZ_MESSAGES", per_output.to_string())
        .output()
        .wrap_err("`dora` on PATH (scripts/setup puts it there)")?;
    let text = format!("{}{}", String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr));
    std::fs::write(out.join("fuzz.log"), &text)?;
    let summaries: BTreeMap<String, serde_json::Value> = text.lines().filter_map(eyerac::telemetry::parse_summary).filter_map(|v| Some((v["node"].as_str()?.to_string(), v))).collect();
    let counts = |v: &serde_json::Value| -> BTreeMap<String, u64> { v.as_object().into_iter().flatten().filter_map(|(k, n)| Some((k.clone(), n.as_u64()?))).collect() };
    let sent = summaries.get("fuzz-peer").map(|p| counts(&p["sent"])).unwrap_or_default();
    let messages: u64 = sent.values().sum();
    let mut consumers = Vec::new();
    for (node, inputs) in CONSUMERS {
        let s = summaries.get(node);
        let received = s.map(|s| counts(&s["received"])).unwrap_or_default();
        let dropped = s.map(|s| counts(&s["dropped"])).unwrap_or_default();
        let mut problems = Vec::new();
        if s.is_none() {
            problems.push("no summary at the end (not up?)".to_string());
        }
        for input in inputs {
            let n = received.get(*input).copied().unwrap_or(0);
            if (n as f64) < MIN_TAKEN_SHARE * per_output as f64 {
                problems.push(format!("took {n} {input} messages of {per_output}"));
            }
        }
        let dropped_total = dropped.values().sum();
        if dropped_total == 0 {
            problems.push("counted no drop".into());
        }
        consumers.push(Consumer { node: node.into(), up_at_the_end: s.is_some(), received, dropped, dropped_total, problems });
    }
    let panics = text.matches("panicked at").count();
    let drops_counted = consumers.iter().map(|c| c.dropped_total).sum();
    let passed = o.status.success() && panics == 0 && messages > 0 && consumers.iter().all(|c| c.problems.is_empty());
    let summary = Summary {
        messages,
        per_output: per_output as u64,
        consumers,
        drops_counted,
        panics,
        dora_run_succeeded: o.status.success(),
        passed,
        command: std::env::args().collect::<Vec<_>>().join(" "),
        commit: crate::commit_of(root),
    };
    std::fs::write(out.join("summary.json"), serde_json::to_string_pretty(&summary)?)?;
    println!("fuzz through dora: {messages} messages on {} outputs, {drops_counted} drops counted, {panics} panics", sent.len());
    for c in &summary.consumers {
        println!("  {:<12} {:>6} dropped  {}", c.node, c.dropped_total, if c.problems.is_empty() { "ok".to_string() } else { c.problems.join("; ") });
    }
    if !passed {
        bail!("fuzz through dora failed (dora run {}; see {})", if summary.dora_run_succeeded { "succeeded" } else { "failed" }, out.join("fuzz.log").display());
    }
    Ok(())
}
