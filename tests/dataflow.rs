//! Runs the embedded-default dataflow with `dora run` and checks that data
//! crossed every edge it declares, from the nodes' own stop-time summaries;
//! that the user's looks became selections, matches and goals on the right
//! objects; that the user heard the gaze cursor's cues in order; and that
//! the live view recorded all of it.

use std::time::Duration;

use eyerac_system_tests::{edges, repo_root, run_dataflow};

/// The tests here that run the embedded default simulate Pupil Capture,
/// each on its own port; one at a time all the same (two dataflows on two
/// cores starve each other).
static DATAFLOW: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// The embedded default's node executables, built (the operator libraries
/// come with the workspace build).
fn embedded_binaries() {
    for bin in ["eyerac-pupil-capture-sim", "eyerac-pupil-source", "eyerac-monitor", "eyerac-robot-camera-sim", "eyerac-localizer", "eyerac-openarm-adapter", "eyerac-feedback"] {
        eyerac_system_tests::binary(bin);
    }
}

#[test]
fn embedded_default_moves_data_across_every_edge() {
    let _dataflow = DATAFLOW.lock().unwrap_or_else(|e| e.into_inner());
    let root = repo_root();
    embedded_binaries();
    let report = std::env::temp_dir().join(format!("eyerac-monitor-{}.json", std::process::id()));
    let rrd = std::env::temp_dir().join(format!("eyerac-live-view-{}.rrd", std::process::id()));
    let wav = std::env::temp_dir().join(format!("eyerac-feedback-embedded-{}.wav", std::process::id()));
    // 30 s: SU1's looks cycle every 8.8 s (drink, place, pick); a goal needs
    // a verified match, and the robot takes ~9 s to do it.
    let run = run_dataflow(
        "dataflow.embedded.yml",
        Duration::from_secs(30),
        &[("MONITOR_REPORT", report.to_str().unwrap()), ("LIVE_VIEW_SAVE", rrd.to_str().unwrap()), ("FEEDBACK_AUDIO", "wav"), ("FEEDBACK_WAV", wav.to_str().unwrap())],
    );
    assert!(run.success, "dora run failed:\n{}", run.output);
    let yaml: serde_yaml::Value = serde_yaml::from_str(&std::fs::read_to_string(root.join("dataflow.embedded.yml")).unwrap()).unwrap();
    let edges = edges(&yaml);
    assert!(!edges.is_empty());
    for (node, input, src, output) in &edges {
        if (node.as_str(), input.as_str()) == ("arm", "cancel") {
            continue; // only a look at the stop pictogram sends one; SU1 has none
        }
        if node.starts_with("openarm-") {
            // dora-hub's nodes print no summary: the adapter's hand_pose
            // (from FK, from MuJoCo) and its targets sent show their edges.
            continue;
        }
        let received = run.summaries.get(node).map(|s| s["received"][input].as_u64().unwrap_or(0));
        assert!(received.unwrap_or(0) > 0, "edge {src}/{output} -> {node}/{input}: nothing received (summary {:?})\n{}", run.summaries.get(node), run.output);
        if let Some(s) = run.summaries.get(src) {
            assert!(s["sent"][output].as_u64().unwrap_or(0) > 0, "{src} never sent {output}");
        }
    }
    // What crossed is valid: scene frames at (close to) the rate the
    // simulated camera made them, decodable, fresh; robot colour and depth
    // alongside. The camera asks for 10 Hz, but its ray casting shares two
    // cores with the chain: on a slow machine it makes fewer (it says how
    // many it passed over), and what the chain must do is carry those.
    let r: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&report).unwrap()).unwrap();
    let _ = std::fs::remove_file(&report);
    let world = &r["world_image"];
    assert_eq!(world["invalid"], 0, "{r}");
    let capture = capture_sim_counters(&run.output);
    let (made, passed_over) = (capture("frames"), capture("frames_dropped"));
    let made_hz = 10.0 * made as f64 / (made + passed_over).max(1) as f64;
    assert!(made_hz >= 3.0, "the simulated world camera made {made} frames and passed over {passed_over}: too slow a machine to say anything");
    assert!(world["rate_hz"].as_f64().unwrap() > 0.8 * made_hz, "the camera made {made_hz:.1} Hz: {r}");
    assert!(world["count"].as_u64().unwrap() as f64 > 6.0 * made_hz, "the camera made {made_hz:.1} Hz: {r}");
    // Age from the capture instant includes the simulator's ray casting and
    // encoding (it says how long those took); the chain's own share of it,
    // source to monitor, is what must stay small.
    let render_ms = capture("send_delay_ms_total") as f64 / made.max(1) as f64;
    let carried_ms = world["age_ms_p50"].as_f64().unwrap() - render_ms;
    eprintln!("world frames: made at {made_hz:.1} Hz in {render_ms:.0} ms each, {carried_ms:.0} ms older at the monitor (p50)");
    assert!(carried_ms < 150.0, "world frames {carried_ms:.0} ms old beyond the {render_ms:.0} ms the simulator took to make them: {r}");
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
    for (path, archetype) in [
        ("/world/image", "EncodedImage"),
        ("/world/gaze", "Points2D"),
        ("/world/pictograms", "Boxes2D"),
        ("/robot/image", "EncodedImage"),
        ("/robot/detections", "Boxes2D"),
        ("/base/camera", "Pinhole"),
        ("/base/camera", "Transform3D"),
        ("/robot/depth", "DepthImage"),
        ("/robot/match/primary", "Boxes2D"),
        ("/log/matcher", "TextLog"),
        ("/base/target", "Transform3D"),
        ("/base/object", "Points3D"),
        ("/cursor/state", "TextDocument"),
        ("/log/cursor", "TextLog"),
    ] {
        let e = &entities[path];
        assert!(e["archetypes"].as_array().is_some_and(|a| a.iter().any(|x| x == archetype)) && e["rows"].as_u64().unwrap_or(0) > 0, "{path}: no {archetype} in {entities}");
    }
    assert!(entities["/world/image"]["rows"].as_u64().unwrap() >= 20, "world video at ≥ 2 Hz in the recording: {entities}");
    assert_eq!(run.summaries["live-view"]["dropped"], serde_json::json!({}), "{}", run.summaries["live-view"]);
    let source = &run.summaries["pupil-source"];
    assert_eq!(source["dropped"], serde_json::json!({}), "no message lost: {source}");
    assert!(source["events"]["connected"].as_u64().unwrap_or(0) >= 1, "{source}");
    the_looks_became_the_right_goals_and_the_user_heard_them(&run, &wav);
}

/// The Pupil Capture simulator's counters, from the summary it prints when
/// it stops (world frames sent, passed over, the time it took to make them).
fn capture_sim_counters(output: &str) -> impl Fn(&str) -> u64 + '_ {
    let stats = output.lines().find_map(|l| l.split("pupil-capture-sim: stopped after ").nth(1)).unwrap_or_else(|| panic!("the Capture simulator printed no counters:\n{output}"));
    move |name: &str| stats.split(&format!(" {name}: ")).nth(1).and_then(|r| r.split([',', ' ']).next()).and_then(|n| n.parse().ok()).unwrap_or_else(|| panic!("no {name} in {stats}"))
}

/// The chain's decisions in the run: every goal is for the object whose
/// pictogram carries its task (never another object), placed within 3 cm
/// of it; every selection got its answer; the WAV holds the gaze cursor's
/// cues in the order it sent them.
fn the_looks_became_the_right_goals_and_the_user_heard_them(run: &eyerac_system_tests::DataflowRun, wav: &std::path::Path) {
    let root = repo_root();
    let su1 = eyerac_sim::scene::scenario::Scenario::load(&root.join("scenarios/su1.yml"), &root).unwrap();
    let truth = su1.robot_truth(0, 0.0);
    // "localizer: goal selection-N <task> at [x, y, z] (…)"
    let goals: Vec<(String, [f64; 3])> = run
        .tagged("localizer: goal selection-")
        .iter()
        .map(|l| {
            let task = l.split_whitespace().nth(1).unwrap().to_string();
            let xyz = l.split('[').nth(1).and_then(|r| r.split(']').next()).unwrap();
            let v: Vec<f64> = xyz.split(',').map(|c| c.trim().parse().unwrap()).collect();
            (task, [v[0], v[1], v[2]])
        })
        .collect();
    assert!(!goals.is_empty(), "no goal in the run; {}\n\nthe whole output:\n{}", run.decisions(), run.output);
    for (task, at) in &goals {
        let owner = &truth.pictograms.iter().find(|p| &p.task == task).unwrap_or_else(|| panic!("SU1 has no {task} card")).object_id;
        let object = truth.objects.iter().find(|o| &o.id == owner).unwrap();
        let d = ((at[0] - object.position[0]).powi(2) + (at[1] - object.position[1]).powi(2) + (at[2] - object.position[2]).powi(2)).sqrt();
        assert!(d < 0.03, "{task} goal at {at:?}: {:.0} mm from {owner} at {:?}", d * 1e3, object.position);
        let nearest = truth
            .objects
            .iter()
            .min_by(|a, b| {
                let da: f64 = (0..3).map(|i| (a.position[i] - at[i]).powi(2)).sum();
                let db: f64 = (0..3).map(|i| (b.position[i] - at[i]).powi(2)).sum();
                da.total_cmp(&db)
            })
            .unwrap();
        assert_eq!(&nearest.id, owner, "{task} goal nearest {} instead", nearest.id);
    }
    // "gaze-cursor: cue <kind> (<task>): <text>", in the order sent.
    let cues: Vec<&str> = run.tagged("gaze-cursor: cue ").iter().map(|l| l.split_whitespace().next().unwrap()).collect();
    assert_eq!(cues.first(), Some(&"selected"), "{cues:?}");
    // Each selection is answered before the next: sent (then robot done) or rejected.
    let mut rest = &cues[..];
    while !rest.is_empty() {
        match rest {
            ["selected", "sent", "robot-done", tail @ ..] | ["selected", "rejected", tail @ ..] => rest = tail,
            ["selected", "sent"] | ["selected"] => break, // the run stopped mid-selection
            _ => panic!("cue order {cues:?}; {}", run.decisions()),
        }
    }
    // One sent cue per goal; where the run stopped mid-selection, that
    // selection's goal may be logged before its cue comes back.
    let sent = cues.iter().filter(|&&c| c == "sent").count();
    let last_goal_in_flight = cues.last() == Some(&"selected") && goals.len() == sent + 1;
    assert!(goals.len() == sent || last_goal_in_flight, "one sent cue per goal ({} goals): {cues:?}", goals.len());
    // What the user heard, read back from the recording: the same cues.
    let heard = eyerac::feedback::identify(&eyerac::feedback::read_wav(wav).unwrap());
    let earcons: Vec<&str> = heard.iter().filter_map(|h| h.kind.map(|k| k.as_str())).collect();
    assert_eq!(earcons, cues, "{heard:?}");
    assert!(heard.iter().any(|h| h.kind.is_none()), "phrases spoken: {heard:?}");
    for f in [wav.to_path_buf(), eyerac::feedback::log_path(wav)] {
        let _ = std::fs::remove_file(f);
    }
    let cursor = &run.summaries["gaze-cursor"];
    assert_eq!(cursor["dropped"].get("no-image-for-frame"), None, "{cursor}");
    assert_eq!(run.summaries["feedback"]["dropped"], serde_json::json!({}), "{}", run.summaries["feedback"]);
}

/// `(node id, machine id)` of every node with a `deploy: {machine}`.
fn placement_of(yaml: &serde_yaml::Value) -> Vec<(String, String)> {
    yaml["nodes"].as_sequence().into_iter().flatten().filter_map(|n| Some((n["id"].as_str()?.to_string(), n["deploy"]["machine"].as_str()?.to_string()))).collect()
}

#[test]
fn the_distributed_variant_is_the_embedded_default_placed_on_two_machines() {
    let root = repo_root();
    let read = |f: &str| -> serde_yaml::Value { serde_yaml::from_str(&std::fs::read_to_string(root.join(f)).unwrap()).unwrap() };
    let (embedded, mut distributed) = (read("dataflow.embedded.yml"), read("dataflow.distributed.yml"));
    let placement = placement_of(&distributed);
    let on = |m: &str| placement.iter().filter(|p| p.1 == m).map(|p| p.0.as_str()).collect::<Vec<_>>();
    assert_eq!(on("gpu"), ["matcher", "localizer"], "{placement:?}");
    assert!(
        ["pupil-capture-sim", "pupil-source", "robot-camera-sim", "gaze-cursor", "arm", "openarm-ik", "openarm-mujoco", "openarm-fk", "feedback"].iter().all(|n| on("wheelchair").contains(n)),
        "{placement:?}"
    );
    // The stop path never crosses machines: dora 1.1 publishes between
    // daemons with Zenoh's drop-on-congestion, so a cancel sent across
    // could be lost under the cameras' traffic (docs/distributed.md).
    let machine_of = |node: &str| placement.iter().find(|p| p.0 == node.split('/').next().unwrap_or(node)).map(|p| p.1.clone());
    let stop_path: Vec<_> = eyerac_system_tests::inputs(&distributed).into_iter().filter(|(_, id, _, _)| id == "cancel" || id == "heartbeat").collect();
    assert!(stop_path.iter().any(|(target, id, _, _)| target == "arm" && id == "cancel"), "{stop_path:?}");
    for (target, id, source, _) in &stop_path {
        assert!(machine_of(target).is_some() && machine_of(target) == machine_of(source), "{target}/{id} from {source} crosses machines: {placement:?}");
    }
    // Its data paths and operator libraries are given from the daemon's
    // working folder (`../../`).
    let from_root = |v: &mut serde_yaml::Value| {
        if let Some(t) = v.as_str().filter(|t| t.contains("../../")) {
            *v = t.replace("../../", "").into();
        }
    };
    for node in distributed["nodes"].as_sequence_mut().unwrap() {
        node.as_mapping_mut().unwrap().remove("deploy");
        if let Some(args) = node.get_mut("args") {
            from_root(args);
        }
        let env_from_root = |env: Option<&mut serde_yaml::Value>| {
            for (_, v) in env.and_then(|e| e.as_mapping_mut()).into_iter().flatten() {
                from_root(v);
            }
        };
        env_from_root(node.get_mut("env"));
        for op in node.get_mut("operators").and_then(|o| o.as_sequence_mut()).into_iter().flatten() {
            // An operator's library is opened from the working folder too.
            if let Some(lib) = op.get_mut("shared-library") {
                from_root(lib);
            }
            env_from_root(op.get_mut("env"));
        }
    }
    let nodes = |y: &serde_yaml::Value| y["nodes"].as_sequence().cloned().unwrap_or_default();
    let differ: Vec<String> = nodes(&distributed).iter().zip(nodes(&embedded)).filter(|(a, b)| *a != b).map(|(a, _)| a["id"].as_str().unwrap_or("?").to_string()).collect();
    assert!(distributed == embedded, "dataflow.distributed.yml must be dataflow.embedded.yml plus deploy keys (and ../../ paths); differs at {differ:?}");
    assert_eq!(placement.len(), embedded["nodes"].as_sequence().unwrap().len(), "every node placed");

    // Run on a coordinator and two daemons on loopback: the same loop
    // closes, with the matcher and localizer on the other machine.
    let _dataflow = DATAFLOW.lock().unwrap_or_else(|e| e.into_inner());
    let wav = std::env::temp_dir().join(format!("eyerac-feedback-distributed-{}.wav", std::process::id()));
    let placement: Vec<(&str, &str)> = placement.iter().map(|(n, m)| (n.as_str(), m.as_str())).collect();
    let run = eyerac_system_tests::run_distributed(
        "dataflow.distributed.yml",
        &placement,
        Duration::from_secs(30),
        &[("FEEDBACK_AUDIO", "wav"), ("FEEDBACK_WAV", wav.to_str().unwrap()), ("LIVE_VIEW_SAVE", "")],
    );
    assert!(run.success, "dataflow failed:\n{}", run.output);
    for (node, input) in [("matcher", "selection"), ("localizer", "match_result"), ("gaze-cursor", "match_result"), ("arm", "goal"), ("localizer", "goal_status")] {
        assert!(run.summaries.get(node).and_then(|s| s["received"][input].as_u64()).unwrap_or(0) > 0, "{node}/{input}: nothing crossed\n{}", run.output);
    }
    the_looks_became_the_right_goals_and_the_user_heard_them(&run, &wav);
}

/// The dead-man rule through dora: while the arm works on SU1's first goal
/// (60 s long here), the robot camera drops out for 3 s (the user hears
/// "robot camera lost", then "back"; the task goes on), then the gaze
/// cursor is stopped — the user's stop
/// look can no longer work. Its heartbeat stops with it, and the arm halts
/// the goal on its own within 0.5 s of the last one, and says so.
#[test]
fn the_arm_halts_when_the_gaze_cursor_goes_silent_during_a_task() {
    let _dataflow = DATAFLOW.lock().unwrap_or_else(|e| e.into_inner());
    embedded_binaries();
    let wav = std::env::temp_dir().join(format!("eyerac-feedback-deadman-{}.wav", std::process::id()));
    // 30 s: the arm stack's Python nodes (MuJoCo, IK, FK) take 10-15 s to
    // start beside the rest, so the first look, and the camera's dropout,
    // come late; the cursor stops after the camera is back.
    let stop = [eyerac_system_tests::Action { at: Duration::from_secs(30), prepare: None, args: &["node", "stop", "gaze-cursor"] }];
    let (run, done) = eyerac_system_tests::run_on_daemons(
        "dataflow.embedded.yml",
        &[],
        Duration::from_secs(37),
        // The robot camera drops out for 3 s first (injected): the user
        // hears it lost and back, the task goes on.
        &[("OPENARM_TASK_S", "60"), ("ROBOT_CAMERA_DROP", "14+3"), ("FEEDBACK_AUDIO", "wav"), ("FEEDBACK_WAV", wav.to_str().unwrap()), ("LIVE_VIEW_SAVE", "")],
        &stop,
    );
    let heard = std::fs::read_to_string(eyerac::feedback::log_path(&wav)).unwrap_or_default();
    for f in [wav.clone(), eyerac::feedback::log_path(&wav)] {
        let _ = std::fs::remove_file(f);
    }
    assert!(heard.lines().any(|l| l.contains("\"fault\"") && l.contains("robot camera lost")), "the user heard no fault cue: {heard}");
    assert!(heard.lines().any(|l| l.contains("\"recovered\"") && l.contains("robot camera back")), "the user did not hear it back: {heard}");
    let lines: Vec<&str> = run.output.lines().filter(|l| l.contains("openarm-adapter: selection-")).collect();
    let executing = lines.iter().position(|l| l.contains(" executing ")).unwrap_or_else(|| panic!("no goal ran before the stop: {lines:?}\n{done:?}\n{}", run.output));
    let halted = lines[executing..].iter().find(|l| l.contains("aborted halted: no heartbeat")).unwrap_or_else(|| panic!("the arm never halted: {lines:?}\n{done:?}"));
    // "… no heartbeat for 0.37 s …": how long it ran deaf.
    let silent_s: f64 = halted.split("no heartbeat for ").nth(1).and_then(|r| r.split(' ').next()).and_then(|v| v.parse().ok()).expect("a duration");
    eprintln!("cursor stopped at {:.2}; the arm: {halted}", done[0].0);
    assert!(silent_s <= 0.5, "halted {silent_s} s after the last heartbeat: {halted}");
    assert!(!lines.iter().any(|l| l.contains(" succeeded ")), "{lines:?}");
}

/// A node that crashes comes back alone (`restart_policy: on-failure` on
/// every node of the shipped dataflows, tests/dataflow_edges.rs): the
/// localizer is killed (SIGKILL) 20 s into SU1 (once every node has
/// started: the arm stack's Python nodes take 10-15 s), dora restarts it, and the
/// chain sends goals again — without restarting any other node.
#[test]
fn a_crashed_localizer_comes_back_alone_and_the_chain_works_again() {
    let _dataflow = DATAFLOW.lock().unwrap_or_else(|e| e.into_inner());
    embedded_binaries();
    let wav = std::env::temp_dir().join(format!("eyerac-feedback-crash-{}.wav", std::process::id()));
    let kill = || {
        let st = std::process::Command::new("pkill").args(["-KILL", "-f", "target/release/eyerac-localizer"]).status().expect("pkill");
        assert!(st.success(), "no localizer process to kill");
    };
    let crash = [eyerac_system_tests::Action { at: Duration::from_secs(20), prepare: Some(&kill), args: &["node", "list"] }];
    let (run, _) = eyerac_system_tests::run_on_daemons(
        "dataflow.embedded.yml",
        &[],
        Duration::from_secs(48),
        &[("FEEDBACK_AUDIO", "wav"), ("FEEDBACK_WAV", wav.to_str().unwrap()), ("LIVE_VIEW_SAVE", "")],
        &crash,
    );
    for f in [wav.clone(), eyerac::feedback::log_path(&wav)] {
        let _ = std::fs::remove_file(f);
    }
    let lines: Vec<&str> = run.output.lines().collect();
    // Its own start lines (dora also repeats the dead one's stderr).
    let starts: Vec<usize> = lines.iter().enumerate().filter(|(_, l)| l.contains("stdout localizer: localizer: catalog ")).map(|(i, _)| i).collect();
    assert_eq!(starts.len(), 2, "the localizer started once and once more after the crash:\n{}", run.output);
    let goals_after = lines[starts[1]..].iter().filter(|l| l.contains("localizer: goal selection-")).count();
    assert!(goals_after >= 1, "no goal after the restart:\n{}", run.output);
    // Nobody else restarted.
    for once in ["openarm-adapter: arm origin ", "connected to Pupil Capture", "gaze-cursor: catalog "] {
        assert_eq!(lines.iter().filter(|l| l.contains(once)).count(), 1, "{once}:\n{}", run.output);
    }
}

/// `dataflow.yml` (real hardware) and the embedded default are one
/// description: the embedded default is dataflow.yml with the cameras
/// simulated and the detectors taken from the scene's truth. Node by node,
/// nothing else may differ but the Pupil port (the simulator's own, so a
/// real Capture is never disturbed).
#[test]
fn dataflow_yml_runs_each_shipped_model_at_the_thresholds_its_card_chose() {
    // The card (models/<kind>.json) is the one place the operating
    // thresholds are chosen (on validation views); the dataflow must say
    // the same, and every model it names must be shipped.
    let root = repo_root();
    let flow: serde_yaml::Value = serde_yaml::from_str(&std::fs::read_to_string(root.join("dataflow.yml")).unwrap()).unwrap();
    let mut seen = 0;
    for node in flow["nodes"].as_sequence().unwrap() {
        let Some(model) = node["env"]["YOLO_MODEL"].as_str() else { continue };
        seen += 1;
        assert!(root.join(model).is_file(), "{model} is not shipped");
        let card: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(root.join(model.replace(".onnx", ".json"))).unwrap()).unwrap();
        let threshold = &card["threshold"];
        let said: f64 = node["env"]["YOLO_CONFIDENCE"].as_str().unwrap_or("0.5").parse().unwrap();
        assert!((said - threshold["confidence"].as_f64().unwrap()).abs() < 1e-9, "{model}: YOLO_CONFIDENCE {said}, card {threshold}");
        let per_class: std::collections::BTreeMap<String, f64> = threshold["per_class"].as_object().unwrap().iter().map(|(k, v)| (k.clone(), v.as_f64().unwrap())).collect();
        let said: std::collections::BTreeMap<String, f64> = node["env"]["YOLO_CLASS_CONFIDENCE"]
            .as_str()
            .unwrap_or("")
            .split(',')
            .filter(|p| !p.is_empty())
            .map(|p| {
                let (k, v) = p.split_once('=').unwrap();
                (k.trim().to_string(), v.trim().parse().unwrap())
            })
            .collect();
        assert_eq!(said, per_class, "{model}: YOLO_CLASS_CONFIDENCE against its card");
    }
    assert_eq!(seen, 2, "both detectors");
}

#[test]
fn dataflow_yml_is_the_embedded_default_with_the_hardware_sources() {
    let root = repo_root();
    let read = |f: &str| -> serde_yaml::Value { serde_yaml::from_str(&std::fs::read_to_string(root.join(f)).unwrap()).unwrap() };
    let (real, embedded) = (read("dataflow.yml"), read("dataflow.embedded.yml"));
    let ids = |y: &serde_yaml::Value| y["nodes"].as_sequence().unwrap().iter().map(|n| n["id"].as_str().unwrap().to_string()).collect::<Vec<_>>();
    let (real_ids, embedded_ids) = (ids(&real), ids(&embedded));
    // Every part of the system, on hardware.
    for id in
        ["pupil-source", "realsense", "yolo-pictograms", "yolo-objects", "gaze-cursor", "matcher", "localizer", "arm", "openarm-ik", "openarm-mujoco", "openarm-fk", "feedback", "monitor", "live-view"]
    {
        assert!(real_ids.iter().any(|r| r == id), "dataflow.yml has no {id}: {real_ids:?}");
    }
    let hardware = ["realsense", "yolo-pictograms", "yolo-objects"];
    let simulated = ["pupil-capture-sim", "robot-camera-sim"];
    assert_eq!(
        real_ids.iter().filter(|i| !hardware.contains(&i.as_str())).collect::<Vec<_>>(),
        embedded_ids.iter().filter(|i| !simulated.contains(&i.as_str())).collect::<Vec<_>>(),
        "the same nodes, in the same order"
    );
    // The simulators' streams, named as the hardware's.
    let renamed = |v: &serde_yaml::Value| -> serde_yaml::Value {
        let text = serde_yaml::to_string(v).unwrap();
        let text = text
            .replace("pupil-capture-sim/pictograms", "yolo-pictograms/yolo/detections")
            .replace("robot-camera-sim/detections", "yolo-objects/yolo/detections")
            .replace("robot-camera-sim/", "realsense/");
        serde_yaml::from_str(&text).unwrap()
    };
    let node = |y: &serde_yaml::Value, id: &str| y["nodes"].as_sequence().unwrap().iter().find(|n| n["id"].as_str() == Some(id)).cloned().unwrap();
    for id in real_ids.iter().filter(|i| !hardware.contains(&i.as_str())) {
        let (mut r, mut e) = (node(&real, id), renamed(&node(&embedded, id)));
        for n in [&mut r, &mut e] {
            if let Some(env) = n.get_mut("env").and_then(|v| v.as_mapping_mut()) {
                env.remove("PUPIL_PORT");
            }
        }
        assert_eq!(r, e, "node {id} differs between dataflow.yml and dataflow.embedded.yml");
    }
    // Real hardware on the standard Pupil Remote port; the simulator elsewhere.
    assert_eq!(node(&real, "pupil-source")["env"]["PUPIL_PORT"].as_str(), Some("50020"));
    assert_ne!(node(&embedded, "pupil-source")["env"]["PUPIL_PORT"].as_str(), Some("50020"));
}

/// `dataflow.yml` itself, as a person starts it — the shipped YOLO models,
/// gaze cursor, matcher, localizer, dora-hub's OpenArm stack, feedback,
/// monitor, live view — with simulators behind its two hardware endpoints
/// and nothing else of the file changed: the Capture simulator serves
/// SU1's head camera on the Pupil Remote port its pupil-source reads (the
/// port moved to a free one), and its realsense node plays a session
/// rendered from the same scenario (its other endpoint, `--replay`, in
/// place of `--live`). The user's looks become goals on the right objects,
/// the arm does them, the user hears it.
#[test]
fn dataflow_yml_itself_turns_looks_into_goals_with_simulators_behind_its_hardware_endpoints() {
    let _dataflow = DATAFLOW.lock().unwrap_or_else(|e| e.into_inner());
    let root = repo_root();
    embedded_binaries();
    eyerac_system_tests::binary("eyerac-realsense-source");
    let id = std::process::id();
    let session = std::env::temp_dir().join(format!("eyerac-dataflow-yml-session-{id}"));
    let _ = std::fs::remove_dir_all(&session);
    let su1 = eyerac_sim::scene::scenario::Scenario::load(&root.join("scenarios/su1.yml"), &root).unwrap();
    // 3 s of the robot's camera at 10 Hz, looped (the table stands still).
    eyerac_sim::scene::export::render_session(&su1, &session, 3.0, 1.0, 10.0, 10.0).unwrap();
    let read = |f: &str| -> serde_yaml::Value { serde_yaml::from_str(&std::fs::read_to_string(root.join(f)).unwrap()).unwrap() };
    let (real, embedded) = (read("dataflow.yml"), read("dataflow.embedded.yml"));
    let mut flow = real.clone();
    let nodes = flow["nodes"].as_sequence_mut().unwrap();
    let camera = nodes.iter_mut().find(|n| n["id"].as_str() == Some("realsense")).unwrap();
    assert_eq!(camera["args"].as_str(), Some("--live"), "dataflow.yml's camera is live");
    camera["args"] = format!("--replay {} --loop", session.display()).into();
    // The embedded default's simulated Capture, its boxes left to the
    // shipped pictogram detector.
    let mut capture = embedded["nodes"].as_sequence().unwrap().iter().find(|n| n["id"].as_str() == Some("pupil-capture-sim")).cloned().unwrap();
    let args: Vec<&str> = capture["args"].as_str().unwrap().split_whitespace().filter(|a| *a != "--pictogram-detector").collect();
    capture["args"] = args.join(" ").into();
    for key in ["outputs", "output_types"] {
        capture.as_mapping_mut().unwrap().remove(key);
    }
    nodes.insert(0, capture);
    // Nothing else differs from the file a person starts.
    let strip = |y: &serde_yaml::Value| -> Vec<serde_yaml::Value> {
        y["nodes"].as_sequence().unwrap().iter().filter(|n| !matches!(n["id"].as_str(), Some("realsense" | "pupil-capture-sim"))).cloned().collect()
    };
    assert_eq!(strip(&flow), strip(&real));
    let file = format!(".test-{id}-dataflow-yml-behind-simulators.yml");
    std::fs::write(root.join(&file), serde_yaml::to_string(&flow).unwrap()).unwrap();
    let report = std::env::temp_dir().join(format!("eyerac-monitor-yml-{id}.json"));
    let wav = std::env::temp_dir().join(format!("eyerac-feedback-yml-{id}.wav"));
    // 45 s: the arm stack's Python nodes and the live view take 10-15 s to
    // start, and a look's task about 9 s.
    let run = run_dataflow(&file, Duration::from_secs(45), &[("MONITOR_REPORT", report.to_str().unwrap()), ("LIVE_VIEW_SAVE", ""), ("FEEDBACK_AUDIO", "wav"), ("FEEDBACK_WAV", wav.to_str().unwrap())]);
    let _ = std::fs::remove_file(root.join(&file));
    let _ = std::fs::remove_dir_all(&session);
    assert!(run.success, "dora run failed:\n{}", run.output);
    // The shipped models answered, not the scene's truth.
    for (node, model) in [("yolo-pictograms", "pictograms ("), ("yolo-objects", "objects (")] {
        let loaded = run.output.lines().filter(|l| l.contains(&format!("{node}: yolo: {model}"))).count();
        assert!(loaded >= 1, "{node} did not load its shipped model:\n{}", run.output);
    }
    assert!(!run.output.contains("scene-truth"), "a simulated detector answered");
    let r: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&report).unwrap()).unwrap();
    let _ = std::fs::remove_file(&report);
    for stream in ["world_image", "robot_color", "robot_depth", "pictograms", "robot_detections"] {
        assert_eq!(r[stream]["invalid"], 0, "{stream}: {r}");
        assert!(r[stream]["count"].as_u64().unwrap_or(0) > 20, "{stream}: {r}");
    }
    the_looks_became_the_right_goals_and_the_user_heard_them(&run, &wav);
    assert!(run.tagged("gaze-cursor: cue ").iter().any(|c| c.starts_with("robot-done")), "the arm did no task:\n{}", run.output);
    // "openarm-adapter: selection-N target (x, y, z) hand (x, y, z) m: 0.4 cm":
    // MuJoCo's hand, by forward kinematics, where each goal it did asked.
    let reached: Vec<f64> = run.tagged("openarm-adapter: selection-").iter().filter_map(|l| l.rsplit_once("m: ")?.1.strip_suffix(" cm")?.parse().ok()).collect();
    assert!(!reached.is_empty(), "no goal reached:\n{}", run.output);
    assert!(reached.iter().all(|cm| *cm <= 2.0), "the hand ended {reached:?} cm from the goals' targets");
}
