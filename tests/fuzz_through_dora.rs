//! Mutated messages through a running dataflow: one peer sends 300 per
//! output (every tenth valid) to every typed input of the gaze cursor and
//! matcher operators, the localizer, the OpenArm adapter and the reference
//! arm. No node may fail or panic; each stays up to print its summary, has
//! taken the inputs and counted what it dropped.

use std::time::Duration;

use eyerac_system_tests::{binary, run_dataflow};

#[test]
fn mutated_messages_on_every_input_crash_no_node_and_each_drop_is_counted() {
    for bin in ["eyerac-test-fuzz-peer", "eyerac-localizer", "eyerac-openarm-adapter", "eyerac-robot-sim"] {
        binary(bin);
    }
    let run = run_dataflow("tests/dataflows/fuzz.yml", Duration::from_secs(14), &[]);
    assert!(run.success, "dora run failed:\n{}", run.output);
    assert!(run.output.contains("FUZZ_PEER_DONE 300"), "the peer sent all it had:\n{}", run.output);
    assert!(!run.output.contains("panicked"), "a panic:\n{}", run.output);
    let inputs: [(&str, &[&str]); 5] = [
        ("gaze-cursor", &["world_image", "pictograms", "fixation", "gaze", "robot_camera", "objects", "arm_state", "match_result", "goal_status"]),
        ("matcher", &["selection", "cutout_ahead", "color", "detections"]),
        ("localizer", &["match_result", "depth", "camera_info", "goal_status", "arm_state"]),
        ("arm", &["goal", "cancel", "heartbeat"]),
        ("robot-sim", &["goal", "cancel", "heartbeat"]),
    ];
    let mut dropped_in_all = 0;
    for (node, names) in inputs {
        let s = run.summaries.get(node).unwrap_or_else(|| panic!("{node} printed no summary (not up at the end?):\n{}", run.output));
        for input in names {
            let n = s["received"][input].as_u64().unwrap_or(0);
            assert!(n >= 100, "{node} took {n} {input} messages: {s}");
        }
        let dropped: u64 = s["dropped"].as_object().map(|m| m.values().filter_map(|v| v.as_u64()).sum()).unwrap_or(0);
        assert!(dropped > 0, "{node} dropped nothing of what broke: {s}");
        eprintln!("{node}: {dropped} dropped, by reason {}", s["dropped"]);
        dropped_in_all += dropped;
    }
    eprintln!("fuzz through dora: 13 outputs × 300 messages, {dropped_in_all} drops counted, 0 panics");
}
