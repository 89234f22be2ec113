//! Runs the embedded-default dataflow with `dora run` and checks that data
//! crossed every edge it declares, from the nodes' own stop-time summaries.

use std::time::Duration;

use eyerac_system_tests::{edges, repo_root, run_dataflow};

#[test]
fn embedded_default_moves_data_across_every_edge() {
    let root = repo_root();
    for bin in ["eyerac-pupil-capture-sim", "eyerac-pupil-source", "eyerac-monitor", "eyerac-robot-camera-sim"] {
        eyerac_system_tests::binary(bin);
    }
    let report = std::env::temp_dir().join(format!("eyerac-monitor-{}.json", std::process::id()));
    let run = run_dataflow(
        "dataflow.embedded.yml",
        Duration::from_secs(15),
        &[("MONITOR_REPORT", report.to_str().unwrap())],
    );
    assert!(run.success, "dora run failed:\n{}", run.output);
    let yaml: serde_yaml::Value =
        serde_yaml::from_str(&std::fs::read_to_string(root.join("dataflow.embedded.yml")).unwrap()).unwrap();
    let edges = edges(&yaml);
    assert!(!edges.is_empty());
    for (node, input, src, output) in &edges {
        let received = run.summaries.get(node).map(|s| s["received"][input].as_u64().unwrap_or(0));
        assert!(
            received.unwrap_or(0) > 0,
            "edge {src}/{output} -> {node}/{input}: nothing received (summary {:?})\n{}",
            run.summaries.get(node),
            run.output
        );
        if let Some(s) = run.summaries.get(src) {
            assert!(s["sent"][output].as_u64().unwrap_or(0) > 0, "{src} never sent {output}");
        }
    }
    // What crossed is valid: scene frames at (close to) the 10 Hz asked
    // for, decodable, fresh; robot colour and depth alongside.
    let r: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&report).unwrap()).unwrap();
    let _ = std::fs::remove_file(&report);
    let world = &r["world_image"];
    assert_eq!(world["invalid"], 0, "{r}");
    assert!(world["count"].as_u64().unwrap() > 60, "{r}");
    assert!(world["rate_hz"].as_f64().unwrap() > 7.0, "{r}");
    // Age from the capture instant: includes ray casting and encoding.
    assert!(world["age_ms_p50"].as_f64().unwrap() < 250.0, "{r}");
    assert!(r["fixation"]["count"].as_u64().unwrap() > 30, "{r}");
    for robot in ["robot_color", "robot_depth"] {
        assert_eq!(r[robot]["invalid"], 0, "{r}");
        assert!(r[robot]["count"].as_u64().unwrap() > 60, "{r}");
    }
    let source = &run.summaries["pupil-source"];
    assert_eq!(source["dropped"], serde_json::json!({}), "no message lost: {source}");
    assert!(source["events"]["connected"].as_u64().unwrap_or(0) >= 1, "{source}");
}
