//! The RealSense source node: its replay of a recorded session under dora,
//! and the errors a user meets first (no live support in this build, a
//! wrong resolution, no mode chosen).

use std::process::Command;
use std::time::Duration;

use eyerac_system_tests::{binary, repo_root, run_dataflow};

fn run_node(args: &[&str]) -> (bool, String) {
    let out = Command::new(binary("eyerac-realsense-source")).args(args).env_remove("REALSENSE_REPLAY").output().unwrap();
    (out.status.success(), format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr)))
}

#[test]
fn the_source_says_what_is_missing_before_it_starts() {
    // The default build has no librealsense: --live names the feature.
    let (ok, out) = run_node(&["--live"]);
    assert!(!ok && out.contains("--features live") && out.contains("docs/localizer.md"), "{out}");
    let (ok, out) = run_node(&["--live", "--color", "640"]);
    assert!(!ok && out.contains("expected WIDTHxHEIGHT"), "a wrong resolution is found first: {out}");
    let (ok, out) = run_node(&["--live", "--replay", "x"]);
    assert!(!ok && out.contains("choose one"), "{out}");
    let (ok, out) = run_node(&[]);
    assert!(!ok && out.contains("--live") && out.contains("--replay"), "{out}");
    let (ok, out) = run_node(&["--replay", "/nonexistent-session"]);
    assert!(!ok && out.contains("nonexistent-session"), "{out}");
}

/// A session folder of SU1, `seconds` long at 5 fps, rendered by the scene
/// simulator into a temporary folder named after `name`.
fn recorded_session(name: &str, seconds: u32) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("eyerac-{name}-{}", std::process::id()));
    let out = Command::new(binary("eyerac-scene"))
        .args(["render", "scenarios/su1.yml", "--seconds", &seconds.to_string(), "--fps", "5", "--robot-fps", "5", "--out"])
        .arg(&dir)
        .current_dir(repo_root())
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    dir
}

#[test]
fn a_recorded_session_replays_under_dora() {
    for bin in ["eyerac-scene", "eyerac-monitor", "eyerac-realsense-source"] {
        binary(bin);
    }
    let dir = recorded_session("replay", 1);
    let report = dir.join("monitor.json");
    let run = run_dataflow("tests/dataflows/realsense-replay.yml", Duration::from_secs(4), &[("REALSENSE_REPLAY", dir.to_str().unwrap()), ("MONITOR_REPORT", report.to_str().unwrap())]);
    assert!(run.success, "dora run failed:\n{}", run.output);
    let r: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&report).unwrap()).unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    // One pass over the 5 recorded frames (no --loop), all valid.
    for s in ["robot_color", "robot_depth", "robot_camera_info"] {
        assert_eq!(r[s]["count"], 5, "{s}: {r}");
        assert_eq!(r[s]["invalid"], 0, "{s}: {r}");
    }
    assert_eq!(run.summaries["realsense"]["dropped"], serde_json::json!({}), "{}", run.summaries["realsense"]);
}

#[test]
fn inputs_queued_when_the_source_ends_are_still_delivered() {
    // dora hands a node the end of its inputs (Stop: all inputs closed)
    // ahead of inputs it has queued; a node loop that ended there lost the
    // last messages of a stream. A consumer slower than the replay makes it
    // happen every time (5 of 10 frames, before).
    for bin in ["eyerac-scene", "eyerac-test-slow-sink", "eyerac-realsense-source"] {
        binary(bin);
    }
    let dir = recorded_session("slow-sink", 2);
    let run = run_dataflow("tests/dataflows/slow-sink.yml", Duration::from_secs(10), &[("REALSENSE_REPLAY", dir.to_str().unwrap())]);
    let _ = std::fs::remove_dir_all(&dir);
    assert!(run.success, "dora run failed:\n{}", run.output);
    let counts = run.tagged("SLOW_SINK_COUNTS ");
    assert_eq!(counts.len(), 1, "{}", run.output);
    let counts: serde_json::Value = serde_json::from_str(counts[0]).unwrap();
    // 10 frames, three messages each, all of them consumed (30 × 100 ms:
    // the source has long ended when the sink gets to the last ones).
    assert_eq!(counts, serde_json::json!({"color": 10, "depth": 10, "camera_info": 10}), "{}", run.output);
}
