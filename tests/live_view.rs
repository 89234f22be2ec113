//! The live view (nodes/live-view, Python + rerun SDK): every message kind
//! becomes its entity, and recordings read back with the rerun SDK hold
//! what was logged. Needs the wheels from scripts/setup on PYTHONPATH.

use std::process::Command;

use eyerac_system_tests::repo_root;
use serde_json::Value;

fn python(script: &str, args: &[&str]) -> Value {
    let out = Command::new("python3").arg(repo_root().join(script)).args(args).current_dir(repo_root()).output().expect("python3");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{script} failed:\n{stdout}\n{}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_str(stdout.lines().last().unwrap_or("")).unwrap_or_else(|e| panic!("{script}: {e}\n{stdout}"))
}

#[test]
fn every_message_kind_becomes_its_entity_and_bad_ones_are_counted() {
    let rrd = std::env::temp_dir().join(format!("eyerac-live-view-{}.rrd", std::process::id()));
    let r = python("tests/python/live_view_entities.py", &[rrd.to_str().unwrap()]);
    let _ = std::fs::remove_file(&rrd);
    let e = &r["entities"];
    let has = |path: &str, archetype: &str| e[path]["archetypes"].as_array().is_some_and(|a| a.iter().any(|x| x == archetype));
    for (path, archetype) in [
        ("/world/image", "EncodedImage"),
        ("/world/gaze", "Points2D"),
        ("/world/pictograms", "Boxes2D"),
        ("/robot/image", "EncodedImage"),
        ("/base/camera", "Pinhole"),
        ("/robot/depth", "DepthImage"),
        ("/robot/detections", "Boxes2D"),
        ("/robot/match/primary", "Boxes2D"),
        ("/robot/card", "LineStrips2D"),
        ("/log/matcher", "TextLog"),
        ("/base/target", "Transform3D"),
        ("/base/object", "Points3D"),
        ("/log/robot", "TextLog"),
        ("/cursor/state", "TextDocument"),
        ("/log/cursor", "TextLog"),
    ] {
        assert!(has(path, archetype), "{path}: no {archetype} in {e}");
    }
    // An accepted and a rejected match: both in the matcher's log.
    assert_eq!(e["/log/matcher"]["rows"], 2, "{e}");
    // A gaze point before any world frame, a truncated image, a goal with a
    // short point cloud (nothing of it logged), an unknown input: counted.
    assert_eq!(r["dropped"], serde_json::json!({"bad-input": 3, "unknown-input": 1}), "{r}");
    assert_eq!(e["/base/target"]["rows"], 1, "the broken goal left no target: {e}");
}
