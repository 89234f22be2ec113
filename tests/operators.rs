//! The dora operators, loaded by dora's own runtime, against scripted peers.

use std::time::Duration;

use eyerac_system_tests::run_dataflow;

#[test]
fn gaze_cursor_operator_selects_once_per_look_and_follows_the_goal() {
    {
        let bin = "eyerac-test-cursor-driver";
        eyerac_system_tests::binary(bin);
    }
    eyerac_system_tests::binary("eyerac-feedback");
    let wav = std::env::temp_dir().join(format!("eyerac-feedback-test-{}.wav", std::process::id()));
    let run = run_dataflow("tests/dataflows/gaze-cursor.yml", Duration::from_secs(6), &[("FEEDBACK_WAV", wav.to_str().unwrap())]);
    assert!(run.success, "dora run failed:\n{}", run.output);
    let driver = &run.summaries["cursor-driver"];
    assert_eq!(driver["received"]["selection"], 2, "two looks, two selections: {driver}\n{}", run.output);
    // Each selection's cutout came ahead of it, halfway through its dwell.
    assert_eq!(driver["received"]["cutout_ahead"], 2, "{driver}");
    assert_eq!(driver["events"]["selection-cutout-came-ahead"], 2, "{driver}");
    let cues = *run.tagged("CURSOR_DRIVER_CUES ").first().expect("driver printed its cues");
    assert_eq!(cues.trim(), "selected,sent,robot-done,selected,sent,robot-done", "{}", run.output);
    // What the user would have heard: the same cues, in order, read back
    // from the recording itself; a spoken phrase after each earcon.
    let samples = eyerac::feedback::read_wav(&wav).unwrap();
    let heard = eyerac::feedback::identify(&samples);
    let earcons: Vec<&str> = heard.iter().filter_map(|h| h.kind.map(|k| k.as_str())).collect();
    assert_eq!(earcons.join(","), cues.trim(), "{heard:?}");
    assert!(heard.iter().any(|h| h.kind.is_none()), "phrases spoken (espeak-ng from scripts/setup): {heard:?}");
    let log = std::fs::read_to_string(eyerac::feedback::log_path(&wav)).unwrap();
    let played: Vec<eyerac::feedback::Played> = log.lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    assert_eq!(played.iter().map(|p| p.kind.as_str()).collect::<Vec<_>>().join(","), cues.trim());
    for (p, h) in played.iter().zip(heard.iter().filter(|h| h.kind.is_some())) {
        assert!((p.start_s - h.start_s).abs() < 0.01, "logged {p:?}, heard {h:?}");
        assert!(p.latency_ms >= 0.0, "{p:?}");
    }
    // Nothing queued before the first: its latency is transport and synthesis.
    assert!(played[0].latency_ms < 1000.0, "{:?}", played[0]);
    let feedback = &run.summaries["feedback"];
    assert_eq!(feedback["received"]["cue"], 6, "{feedback}");
    assert_eq!(feedback["dropped"], serde_json::json!({}), "{feedback}");
    for f in [wav.clone(), eyerac::feedback::log_path(&wav)] {
        let _ = std::fs::remove_file(f);
    }
    let cursor = &run.summaries["gaze-cursor"];
    assert_eq!(cursor["dropped"], serde_json::json!({}), "{cursor}");
    assert!(cursor["received"]["fixation"].as_u64().unwrap() > 60, "{cursor}");
}

/// A selection nobody answers (a matcher or robot that never replies)
/// through dora: the gaze cursor beats for its goal while it waits, and
/// at the answer timeout (2 s here) sends a GoalCancel for that very goal
/// at once and stops beating. A goal it never started, reported running,
/// is cancelled by its id.
#[test]
fn an_unanswered_selection_and_a_goal_it_never_started_are_cancelled_across_dora() {
    eyerac_system_tests::binary("eyerac-test-cursor-driver");
    let wav = std::env::temp_dir().join(format!("eyerac-feedback-silent-{}.wav", std::process::id()));
    let run = run_dataflow("tests/dataflows/gaze-cursor.yml", Duration::from_secs(8), &[("DRIVER_SILENT", "1"), ("GAZE_ANSWER_TIMEOUT_S", "2"), ("FEEDBACK_WAV", wav.to_str().unwrap())]);
    for f in [wav.clone(), eyerac::feedback::log_path(&wav)] {
        let _ = std::fs::remove_file(f);
    }
    assert!(run.success, "dora run failed:\n{}", run.output);
    let selections = run.tagged("CURSOR_DRIVER_SELECTION ");
    assert_eq!(selections.len(), 1, "{}", run.output);
    let mut w = selections[0].split_whitespace();
    let (at, id): (f64, u64) = (w.next().unwrap().parse().unwrap(), w.next().unwrap().parse().unwrap());
    let cancels = run.tagged("CURSOR_DRIVER_CANCEL ");
    assert_eq!(cancels.len(), 2, "{}", run.output);
    let foreign: Vec<&str> = cancels[0].splitn(3, ' ').collect();
    assert_eq!((foreign[1], foreign[2]), ("selection-999", "not started by this gaze cursor"), "{cancels:?}");
    let c: Vec<&str> = cancels[1].splitn(3, ' ').collect();
    let cancelled_at: f64 = c[0].parse().unwrap();
    assert_eq!(c[1], eyerac::schema::goal_id_for(id), "the cancel names the selection's goal");
    assert!(c[2].contains("no answer"), "{}", cancels[1]);
    assert!((cancelled_at - at - 2.0).abs() < 0.5, "cancelled {:.2} s after the selection", cancelled_at - at);
    let beats: Vec<f64> = run.tagged("CURSOR_DRIVER_HEARTBEAT ").iter().filter(|b| b.ends_with(&eyerac::schema::goal_id_for(id))).map(|b| b.split(' ').next().unwrap().parse().unwrap()).collect();
    assert!(beats.len() >= 10, "it beat while it waited: {beats:?}");
    assert!(beats.iter().all(|b| *b < cancelled_at + 0.05), "no beat after the cancel: {beats:?} {cancelled_at}");
}

#[test]
fn the_gaze_cursor_is_swapped_live_and_comes_back_idle() {
    // The driver repeats its looks every 4 s; 6 s in, the gaze cursor's
    // runtime node is restarted (a rebuilt operator library is loaded the
    // same way, docs/hot-swap.md) while driver and feedback keep running.
    eyerac_system_tests::binary("eyerac-test-cursor-driver");
    let wav = std::env::temp_dir().join(format!("eyerac-feedback-swap-{}.wav", std::process::id()));
    let restart = [eyerac_system_tests::Action { at: Duration::from_secs(6), prepare: None, args: &["node", "restart", "gaze-cursor"] }];
    let (run, done) =
        eyerac_system_tests::run_on_daemons("tests/dataflows/gaze-cursor.yml", &[], Duration::from_secs(14), &[("DRIVER_REPEAT_S", "4"), ("FEEDBACK_WAV", wav.to_str().unwrap())], &restart);
    for f in [wav.clone(), eyerac::feedback::log_path(&wav)] {
        let _ = std::fs::remove_file(f);
    }
    assert!(run.success, "dataflow failed:\n{}", run.output);
    let loads = run.loads("gaze-cursor");
    assert_eq!(loads.len(), 2, "loaded once, then once more by the swap:\n{}\n{:?}", run.output, done);
    assert!(done[0].0 >= loads[0] && loads[1] >= loads[0] + 5.0, "{loads:?} {done:?}");
    // (arrival, selection id, its producer's load instant)
    let selections: Vec<(f64, u64, f64)> = run
        .tagged("CURSOR_DRIVER_SELECTION ")
        .iter()
        .filter_map(|l| {
            let mut w = l.split_whitespace();
            Some((w.next()?.parse().ok()?, w.next()?.parse().ok()?, producer_loaded(l)?))
        })
        .collect();
    assert_eq!(selections.len(), run.tagged("CURSOR_DRIVER_SELECTION ").len(), "every selection names its producer: {}", run.output);
    let (before, after): (Vec<&(f64, u64, f64)>, Vec<&(f64, u64, f64)>) = selections.iter().partition(|s| s.0 < loads[1]);
    // The data says which instance answered: the old one before, the new one after.
    assert!(before.iter().all(|s| s.2 == loads[0]) && after.iter().all(|s| s.2 == loads[1]), "{selections:?} {loads:?}");
    eprintln!("cursor loaded at {loads:?}; selections {selections:?}");
    assert!(!before.is_empty() && !after.is_empty(), "selections before and after the swap: {selections:?}, swap at {}", loads[1]);
    // The swapped-in cursor was idle: its first selection took a whole dwell
    // it saw itself (1 s), however far the user's look had got.
    assert!(after[0].0 - loads[1] >= 0.95, "first selection {:.3} s after the new cursor started", after[0].0 - loads[1]);
    // Its selection ids are new ones, never a reuse of the old instance's.
    assert!(after.iter().all(|a| before.iter().all(|b| a.1 > b.1)), "{selections:?}");
    // Only the cursor restarted: one driver and one feedback process, running throughout.
    assert_eq!(run.output.matches("CURSOR_DRIVER_CUES").count(), 1, "{}", run.output);
    let driver = &run.summaries["cursor-driver"];
    assert!(driver["sent"]["world_image"].as_u64().unwrap() >= 12 * 25, "the driver sent frames all along: {driver}");
    assert!(run.summaries["feedback"]["received"]["cue"].as_u64().unwrap() >= 4, "{}", run.summaries["feedback"]);
}

#[test]
fn the_matcher_is_swapped_live_and_keeps_answering() {
    // A selection every 2 s; 5 s in, only the matcher's runtime node restarts.
    eyerac_system_tests::binary("eyerac-test-matcher-driver");
    let restart = [eyerac_system_tests::Action { at: Duration::from_secs(5), prepare: None, args: &["node", "restart", "matcher"] }];
    let (run, done) = eyerac_system_tests::run_on_daemons("tests/dataflows/matcher.yml", &[], Duration::from_secs(11), &[("DRIVER_REPEAT_S", "2")], &restart);
    assert!(run.success, "dataflow failed:\n{}", run.output);
    let loads = run.loads("matcher");
    assert_eq!(loads.len(), 2, "loaded once, then once more by the swap:\n{}\n{:?}", run.output, done);
    // (arrival, selection id, accepted, its producer's load instant)
    let results: Vec<(f64, u64, bool, f64)> = run
        .tagged("MATCHER_DRIVER_AT ")
        .iter()
        .filter_map(|l| {
            let mut w = l.split_whitespace();
            Some((w.next()?.parse().ok()?, w.next()?.parse().ok()?, w.next()? == "true", producer_loaded(l)?))
        })
        .collect();
    eprintln!("matcher loaded at {loads:?}; results {results:?}");
    assert_eq!(results.len(), run.tagged("MATCHER_DRIVER_AT ").len(), "every result names its producer: {}", run.output);
    // Each result names the instance that made it; after the swap, the new one.
    assert!(results.iter().all(|r| r.3 == loads[0] || r.3 == loads[1]), "{results:?} {loads:?}");
    assert!(results.iter().filter(|r| r.0 > loads[1] + 0.5).all(|r| r.3 == loads[1]), "{results:?} {loads:?}");
    // The box is found before and after the swap; the new instance answers.
    assert!(results.iter().any(|r| r.0 < loads[1] && r.2) && results.iter().any(|r| r.0 > loads[1] && r.2), "{results:?}");
    // Each selection answered at most once (no duplicate from two instances).
    let mut ids: Vec<u64> = results.iter().map(|r| r.1).collect();
    ids.sort();
    let n = ids.len();
    ids.dedup();
    assert_eq!(ids.len(), n, "{results:?}");
    // The driver ran throughout: one process, one report.
    assert_eq!(run.output.matches("\"node\":\"matcher-driver\"").count(), 1, "{}", run.output);
}

#[test]
fn yolo_operator_detects_on_each_frame_and_drops_truncated_ones() {
    eyerac_system_tests::binary("eyerac-test-yolo-driver");
    let model = eyerac_system_tests::repo_root().join("tests/fixtures/yolo-known-output.onnx");
    let run = run_dataflow("tests/dataflows/yolo.yml", Duration::from_secs(4), &[("YOLO_MODEL", model.to_str().unwrap())]);
    assert!(run.success, "dora run failed:\n{}", run.output);
    let last = *run.tagged("YOLO_DRIVER_LAST ").first().expect("driver got detections");
    // The fixture's known boxes, mapped back to the 96×64 frame (see the detector's unit test).
    assert!(last.starts_with("drink@22.5,22.5,15.0,15.0;eat@24.0,22.5,15.0,15.0;drink@63.0,18.0,9.0,9.0 "), "{last}");
    assert!(last.contains("model=yolo-known-output (EyeRAC test fixture, fixture-1)") && last.ends_with("mismatched=0"), "{last}");
    let yolo = &run.summaries["yolo"];
    let images = yolo["received"]["image"].as_u64().unwrap();
    let sent = yolo["sent"]["detections"].as_u64().unwrap();
    let dropped = yolo["dropped"]["rejected-image"].as_u64().unwrap_or(0);
    assert!(images >= 30 && dropped >= 2 && sent + dropped == images, "{yolo}");
}

#[test]
fn a_new_model_file_is_swapped_in_without_stopping_the_dataflow() {
    // The YOLO instance reads YOLO_MODEL; a new file is put there and only
    // its runtime node restarted (docs/hot-swap.md).
    eyerac_system_tests::binary("eyerac-test-yolo-driver");
    let fixtures = eyerac_system_tests::repo_root().join("tests/fixtures");
    let dir = std::env::temp_dir().join(format!("eyerac-model-swap-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let model = dir.join("objects.onnx");
    std::fs::copy(fixtures.join("yolo-known-output.onnx"), &model).unwrap();
    // When the new file was put in place: the old model must be heard
    // before it and the new one only after (not a fixed delay after the
    // first: under load the first is heard late).
    let swapped_at = std::cell::Cell::new(f64::NAN);
    let put_new_model = || {
        swapped_at.set(eyerac::clock::host_now());
        std::fs::copy(fixtures.join("yolo-coco80.onnx"), &model).unwrap();
    };
    let swap = [eyerac_system_tests::Action { at: Duration::from_secs(4), prepare: Some(&put_new_model), args: &["node", "restart", "yolo"] }];
    let (run, done) = eyerac_system_tests::run_on_daemons("tests/dataflows/yolo.yml", &[], Duration::from_secs(10), &[("YOLO_MODEL", model.to_str().unwrap())], &swap);
    let _ = std::fs::remove_dir_all(&dir);
    assert!(run.success, "dataflow failed:\n{}", run.output);
    let models: Vec<(f64, String)> = run
        .tagged("YOLO_DRIVER_MODEL ")
        .iter()
        .filter_map(|l| {
            let (t, m) = l.split_once(' ')?;
            Some((t.parse().ok()?, m.to_string()))
        })
        .collect();
    let swapped_at = swapped_at.get();
    eprintln!("models heard: {models:?}; model file swapped at {swapped_at:.3}, restart returned at {:.3}", done[0].0);
    assert_eq!(models.len(), 2, "the old model, then the new one: {models:?}\n{}", run.output);
    // Same file name and metadata: the class count and the file's digest differ.
    assert!(models[0].1.contains(" 3 classes #") && models[1].1.contains(" 80 classes #"), "{models:?}");
    assert!(models[0].0 < swapped_at && models[1].0 > swapped_at, "{models:?} swapped at {swapped_at:.3}");
    // Detections stopped at most once (the swap), and not for long.
    let silences = run.tagged("YOLO_DRIVER_SILENCES ").first().expect("driver printed its silences").trim().to_string();
    let long: Vec<f64> = if silences == "none" { vec![] } else { silences.split(',').map(|g| g.parse().unwrap()).collect() };
    assert!(long.len() <= 1 && long.iter().all(|g| *g < 5.0), "silences over 0.5 s: {silences}");
    // The driver ran throughout: one process, one report.
    assert_eq!(run.output.matches("YOLO_DRIVER_LAST").count(), 1, "{}", run.output);
}

#[test]
fn yolo_operator_with_a_missing_model_stays_up_names_it_and_answers_nothing() {
    eyerac_system_tests::binary("eyerac-test-yolo-driver");
    let run = run_dataflow("tests/dataflows/yolo-missing-model.yml", Duration::from_secs(3), &[]);
    // Alive (no crash loop under a restart policy), saying why, every
    // frame a counted drop; the gaze cursor cues the silent detector.
    assert!(run.success, "the dataflow keeps running:\n{}", run.output);
    assert!(run.output.contains("does-not-exist.onnx: model file not found"), "{}", run.output);
    let yolo = &run.summaries["yolo"];
    assert!(yolo["dropped"]["model-not-loaded"].as_u64().unwrap_or(0) > 10, "{yolo}");
    assert_eq!(yolo["sent"], serde_json::json!({}), "{yolo}");
}

#[test]
fn matcher_operator_finds_the_box_of_a_selection_in_the_robot_frame() {
    eyerac_system_tests::binary("eyerac-test-matcher-driver");
    let run = run_dataflow("tests/dataflows/matcher.yml", Duration::from_secs(4), &[]);
    assert!(run.success, "dora run failed:\n{}", run.output);
    let results = run.tagged("MATCHER_DRIVER_RESULT ");
    assert_eq!(results, ["42 pick primary Some(\"comparative\") ok box@95,160 class 7"], "{}", run.output);
    assert_eq!(run.summaries["matcher"]["dropped"], serde_json::json!({}));
}

#[test]
fn localizer_and_robot_turn_matches_into_goals_and_report_back() {
    eyerac_system_tests::binary("eyerac-test-localizer-driver");
    let rrd = std::env::temp_dir().join(format!("eyerac-live-view-localizer-{}.rrd", std::process::id()));
    // As long as across two daemons (below): the live view's Python takes
    // seconds to start on a loaded machine, and the driver's two looks
    // need about 6 s once the dataflow runs.
    let run = run_dataflow("tests/dataflows/localizer.yml", Duration::from_secs(14), &[("LIVE_VIEW_SAVE", rrd.to_str().unwrap())]);
    check_localizer_run(&run, &rrd);
}

#[test]
fn the_localizer_dataflow_takes_the_same_decisions_across_two_daemons() {
    // The camera, the scripted matcher and the arm on the wheelchair's
    // computer; the localizer and the live view on another machine id.
    eyerac_system_tests::binary("eyerac-test-localizer-driver");
    let rrd = std::env::temp_dir().join(format!("eyerac-live-view-2d-{}.rrd", std::process::id()));
    let placement = [("robot-camera", "wheelchair"), ("driver", "wheelchair"), ("robot", "wheelchair"), ("localizer", "gpu"), ("live-view", "gpu")];
    let run_once = || eyerac_system_tests::run_distributed("tests/dataflows/localizer.yml", &placement, Duration::from_secs(14), &[("LIVE_VIEW_SAVE", rrd.to_str().unwrap())]);
    let mut run = run_once();
    // dora 1.1 publishes between daemons with Zenoh's drop-on-congestion
    // (docs/distributed.md): under a loaded machine's camera traffic a
    // small message can be lost on the way. Such a run says nothing about
    // the localizer's decisions (it decided on other inputs), so it runs
    // once more; a second loss, or any wrong decision, fails.
    if lost_in_transport(&run) > 0 {
        eprintln!("{} match result(s) lost between the daemons; running again", lost_in_transport(&run));
        run = run_once();
    }
    assert_eq!(lost_in_transport(&run), 0, "match results lost between the daemons twice running:\n{}", run.output);
    for machine in ["wheelchair", "gpu"] {
        assert!(run.output.contains(&format!("on daemon `{machine}`")), "no node ran on {machine}:\n{}", run.output);
    }
    check_localizer_run(&run, &rrd);
}

/// How many of the driver's match results never reached the localizer.
fn lost_in_transport(run: &eyerac_system_tests::DataflowRun) -> u64 {
    let sent = run.tagged("LOCALIZER_DRIVER_SENT ").first().and_then(|n| n.trim().parse::<u64>().ok()).unwrap_or(0);
    let received = run.summaries.get("localizer").and_then(|l| l["received"]["match_result"].as_u64()).unwrap_or(0);
    sent.saturating_sub(received)
}

/// What the localizer test dataflow must show, wherever its nodes ran.
fn check_localizer_run(run: &eyerac_system_tests::DataflowRun, rrd: &std::path::Path) {
    assert!(run.success, "dora run failed:\n{}", run.output);
    // All four selections' results (two for fill-cup) sent, and all taken.
    assert_eq!(run.tagged("LOCALIZER_DRIVER_SENT "), ["5"], "{}", run.output);
    assert_eq!(lost_in_transport(run), 0, "{}", run.output);
    let goals = run.tagged("LOCALIZER_DRIVER_GOAL ");
    let statuses = run.tagged("LOCALIZER_DRIVER_STATUS ");
    assert_eq!(goals.len(), 2, "{}", run.output);
    // Drink on the cup, within 2 cm of the truth.
    let g1: Vec<&str> = goals[0].split(' ').collect();
    assert_eq!(&g1[..2], ["selection-1", "drink"]);
    assert!(g1[2].parse::<f64>().unwrap() < 20.0, "{}", goals[0]);
    // Fill cup: bottle and cup both located.
    let g3: Vec<&str> = goals[1].split(' ').collect();
    assert_eq!(&g3[..2], ["selection-3", "fill-cup"]);
    assert!(g3[2].parse::<f64>().unwrap() < 20.0 && goals[1].contains("Some("), "{}", goals[1]);
    let of = |goal: &str| -> Vec<String> { statuses.iter().filter(|s| s.starts_with(&format!("{goal} "))).map(|s| s.split(' ').nth(1).unwrap().to_string()).collect() };
    assert_eq!(of("selection-1"), ["accepted", "executing", "succeeded"], "{statuses:?}");
    assert_eq!(of("selection-2"), ["aborted"], "{statuses:?}");
    assert!(statuses.iter().any(|s| s.starts_with("selection-2 aborted localizer: primary bottle: bad box")), "{statuses:?}");
    assert_eq!(of("selection-3"), ["accepted", "executing", "canceled"], "{statuses:?}");
    // A match past its selection's deadline never becomes a goal.
    assert_eq!(of("selection-4"), ["aborted"], "{statuses:?}");
    assert!(statuses.iter().any(|s| s.starts_with("selection-4 aborted localizer: expired")), "{statuses:?}");
    assert_eq!(run.summaries["robot"]["dropped"], serde_json::json!({}));
    // The live view saw the decisions: matched boxes, the targets and their
    // point clouds in the base frame, the robot's reports.
    let out = std::process::Command::new("python3").arg(eyerac_system_tests::repo_root().join("tests/python/rrd_entities.py")).arg(rrd).output().expect("python3");
    let _ = std::fs::remove_file(rrd);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let e: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for (path, archetype) in
        [("/robot/image", "EncodedImage"), ("/robot/match/primary", "Boxes2D"), ("/log/matcher", "TextLog"), ("/base/target", "Transform3D"), ("/base/object", "Points3D"), ("/log/robot", "TextLog")]
    {
        assert!(e[path]["archetypes"].as_array().is_some_and(|a| a.iter().any(|x| x == archetype)), "{path}: no {archetype} in {e}");
    }
    assert_eq!(e["/base/target"]["rows"], 2, "two goals: {e}");
    assert_eq!(run.summaries["live-view"]["dropped"], serde_json::json!({}), "{}", run.summaries["live-view"]);
}

/// The load instant in a message's `producer` ("… build XXXXXXXX loaded T").
fn producer_loaded(line: &str) -> Option<f64> {
    line.split(" loaded ").nth(1)?.split_whitespace().next()?.parse().ok()
}
