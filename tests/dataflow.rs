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
    let rrd = std::env::temp_dir().join(format!("eyerac-live-view-{}.rrd", std::process::id()));
    let run = run_dataflow(
        "dataflow.embedded.yml",
        Duration::from_secs(15),
        &[("MONITOR_REPORT", report.to_str().unwrap()), ("LIVE_VIEW_SAVE", rrd.to_str().unwrap())],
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
    // The live view's recording, read back with the rerun SDK: both
    // cameras, the gaze on the world video, the depth.
    let out = std::process::Command::new("python3").arg(root.join("tests/python/rrd_entities.py")).arg(&rrd).output().expect("python3");
    let _ = std::fs::remove_file(&rrd);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let entities: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for (path, archetype) in [("/world/image", "EncodedImage"), ("/world/gaze", "Points2D"), ("/robot/image", "EncodedImage"), ("/base/camera", "Pinhole"), ("/base/camera", "Transform3D"), ("/robot/depth", "DepthImage")] {
        let e = &entities[path];
        assert!(e["archetypes"].as_array().is_some_and(|a| a.iter().any(|x| x == archetype)) && e["rows"].as_u64().unwrap_or(0) > 0, "{path}: no {archetype} in {entities}");
    }
    assert!(entities["/world/image"]["rows"].as_u64().unwrap() >= 20, "world video at ≥ 2 Hz in the recording: {entities}");
    assert_eq!(run.summaries["live-view"]["dropped"], serde_json::json!({}), "{}", run.summaries["live-view"]);
    let source = &run.summaries["pupil-source"];
    assert_eq!(source["dropped"], serde_json::json!({}), "no message lost: {source}");
    assert!(source["events"]["connected"].as_u64().unwrap_or(0) >= 1, "{source}");
}
