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
    // A truncated image, a goal with a short point cloud (nothing of it
    // logged), an unknown input: counted drops. A gaze point before any
    // world frame (normal at start): an event, not bad input.
    assert_eq!(r["dropped"], serde_json::json!({"bad-input": 2, "unknown-input": 1}), "{r}");
    assert_eq!(r["events"]["gaze-before-first-frame"], 1, "{r}");
    assert_eq!(e["/base/target"]["rows"], 1, "the broken goal left no target: {e}");
}

#[test]
fn the_live_view_streams_to_a_viewer_and_saves_at_once() {
    // `rerun --save` is a viewer's gRPC server without the window: what it
    // receives is what a viewer would show.
    let dir = std::env::temp_dir().join(format!("eyerac-live-view-stream-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (saved, streamed) = (dir.join("saved.rrd"), dir.join("streamed.rrd"));
    let port = eyerac_sim::capture::free_loopback_port().unwrap();
    // The server finishes its file on SIGINT. A shell that starts the tests
    // in the background without job control leaves SIGINT ignored, and an
    // ignored signal is inherited (the test then hung): Python resets it
    // and execs rerun (from scripts/setup, on PATH).
    let reset_sigint = "import os, signal, sys; signal.signal(signal.SIGINT, signal.SIG_DFL); os.execvp('rerun', ['rerun'] + sys.argv[1:])";
    let mut server = Command::new("python3")
        .args(["-c", reset_sigint, "--port", &port.to_string(), "--save"])
        .arg(&streamed)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .expect("python3 on PATH");
    std::thread::sleep(std::time::Duration::from_secs(2));
    let r = python("tests/python/live_view_entities.py", &[saved.to_str().unwrap(), &format!("rerun+http://127.0.0.1:{port}/proxy")]);
    std::thread::sleep(std::time::Duration::from_secs(1));
    // SIGINT: the server finishes its file.
    let _ = Command::new("kill").args(["-INT", &server.id().to_string()]).status();
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(30);
    while server.try_wait().unwrap().is_none() {
        if std::time::Instant::now() > deadline {
            let _ = server.kill();
            panic!("the rerun server did not stop within 30 s of SIGINT");
        }
        std::thread::sleep(std::time::Duration::from_millis(100));
    }
    let back = python("tests/python/rrd_entities.py", &[streamed.to_str().unwrap()]);
    let _ = std::fs::remove_dir_all(&dir);
    for path in ["/world/image", "/robot/match/primary", "/base/object", "/cursor/state"] {
        assert!(r["entities"][path]["rows"].as_u64().unwrap_or(0) > 0, "saved: no {path} in {r}");
        assert_eq!(back[path]["rows"], r["entities"][path]["rows"], "streamed and saved differ at {path}: {back}");
    }
}
