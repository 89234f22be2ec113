//! `eyerac-bench-distributed [SECONDS]`: what a second machine id costs.
//! Runs tests/dataflows/transport.yml (simulated robot camera → monitor)
//! on one daemon (`dora run`), then with camera and monitor on two daemons
//! on loopback, and prints the monitor's age of each stream on arrival
//! (from the frame's host timestamp: rendering included, the same in both
//! runs) and the difference. Needs `. scripts/setup` (dora on PATH).

use std::time::Duration;

use eyerac_system_tests::{DataflowRun, run_dataflow, run_distributed};

fn ages(run: &DataflowRun, report: &std::path::Path) -> serde_json::Value {
    assert!(run.success, "dataflow failed:\n{}", run.output);
    serde_json::from_str(&std::fs::read_to_string(report).expect("monitor report")).expect("report JSON")
}

fn main() {
    let seconds: u64 = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(20);
    let report = std::env::temp_dir().join(format!("eyerac-transport-{}.json", std::process::id()));
    let env = [("MONITOR_REPORT", report.to_str().unwrap())];
    let one = ages(&run_dataflow("tests/dataflows/transport.yml", Duration::from_secs(seconds), &env), &report);
    let placement = [("robot-camera", "wheelchair"), ("monitor", "gpu")];
    let two = ages(&run_distributed("tests/dataflows/transport.yml", &placement, Duration::from_secs(seconds), &env), &report);
    let _ = std::fs::remove_file(&report);
    println!("transport: simulated robot camera (640x480 bgr8 + depth, 10 Hz) → monitor, {seconds} s per run");
    println!("{:<12} {:>10} {:>12} {:>12} {:>12} {:>12}", "stream", "daemons", "frames", "age p50 ms", "age p99 ms", "rate Hz");
    for s in ["robot_color", "robot_depth"] {
        for (label, r) in [("1", &one), ("2", &two)] {
            let f = |k: &str| r[s][k].as_f64().unwrap_or(f64::NAN);
            println!("{s:<12} {label:>10} {:>12} {:>12.2} {:>12.2} {:>12.2}", r[s]["count"].as_u64().unwrap_or(0), f("age_ms_p50"), f("age_ms_p99"), f("rate_hz"));
        }
        let d = |k: &str| two[s][k].as_f64().unwrap_or(f64::NAN) - one[s][k].as_f64().unwrap_or(f64::NAN);
        println!("{s:<12} {:>10} {:>12} {:>12.2} {:>12.2}", "2 − 1", "", d("age_ms_p50"), d("age_ms_p99"));
    }
}
