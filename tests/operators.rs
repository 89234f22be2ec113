//! The dora operators, loaded by dora's own runtime, against scripted peers.

use std::time::Duration;

use eyerac_system_tests::run_dataflow;

#[test]
fn gaze_cursor_operator_selects_once_per_look_and_follows_the_goal() {
    for bin in ["eyerac-test-cursor-driver"] {
        eyerac_system_tests::binary(bin);
    }
    let run = run_dataflow("tests/dataflows/gaze-cursor.yml", Duration::from_secs(6), &[]);
    assert!(run.success, "dora run failed:\n{}", run.output);
    let driver = &run.summaries["cursor-driver"];
    assert_eq!(driver["received"]["selection"], 2, "two looks, two selections: {driver}\n{}", run.output);
    let cues = run.output.lines().find_map(|l| l.split("CURSOR_DRIVER_CUES ").nth(1)).expect("driver printed its cues");
    assert_eq!(cues.trim(), "selected,sent,robot-done,selected,sent,robot-done", "{}", run.output);
    let cursor = &run.summaries["gaze-cursor"];
    assert_eq!(cursor["dropped"], serde_json::json!({}), "{cursor}");
    assert!(cursor["received"]["fixation"].as_u64().unwrap() > 60, "{cursor}");
}
