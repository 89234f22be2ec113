//! The SU evaluation's two modes take the same decisions: the dataflow
//! (`eyerac-eval run`, the embedded default under `dora run`) and the
//! library code in process (`eyerac-eval in-process`), on the same
//! scenario and settings.
//!
//! What "the same" can mean here: the gaze script is the same, so both
//! must make the same selections in the same order (task and the object
//! whose pictogram was selected), and neither may send a goal for an
//! object the other sent elsewhere. Whether a borderline look is sent at
//! all is not compared: in the dataflow the frames a look pairs with
//! depend on timing (which world frame is nearest the dwell's end, which
//! robot frame is newest), each with its own sensor noise, and a look
//! near the inlier threshold goes either way — between two dataflow runs
//! as well. SU3.2 (nothing in the robot's view is the user's object) must
//! send nothing in either mode.

use std::process::Command;

use eyerac_evaluation::matcher::look_times;
use eyerac_sim::scene::scenario::{Scenario, repo_root_of};
use eyerac_system_tests::{binary, repo_root};

const N: usize = 6;

/// One selection's outcome: scenario time, task, selected, matched, sent,
/// correct (sent, for the object the user looked at, with its task).
type Row = (f64, String, String, String, bool, bool);

/// Each selection's outcome, from an outcomes file the tool wrote (scored
/// against the scene truth by `eyerac_evaluation::score`, the same for
/// both modes).
fn outcomes(path: &std::path::Path) -> Vec<Row> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().expect("a header").split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap_or_else(|| panic!("{name} not in {header:?}"));
    let (t, task, selected, matched, sent, correct) = (col("t_s"), col("task"), col("selected"), col("matched"), col("sent"), col("correct"));
    lines
        .map(|l| {
            // The free-text rejection is the last column: the others hold no commas.
            let f: Vec<&str> = l.split(',').collect();
            (f[t].parse().unwrap(), f[task].to_string(), f[selected].to_string(), f[matched].to_string(), f[sent] == "true", f[correct] == "true")
        })
        .collect()
}

/// Runs through the embedded dataflow go one at a time (each has its own
/// Capture port, but two dataflows on two cores starve each other), and
/// the in-process benchmarks' smoke runs take the lock too: their ray
/// tracing beside a dataflow delays its start past the script's first look.
static DATAFLOW: std::sync::Mutex<()> = std::sync::Mutex::new(());

fn one_dataflow_at_a_time() -> std::sync::MutexGuard<'static, ()> {
    DATAFLOW.lock().unwrap_or_else(|e| e.into_inner())
}

/// `eyerac-eval run` of one scenario for one selection, the arm taking
/// 20 s over each task: the records of the run, and their text.
fn run_one_look(scenario: &str, slug: &str) -> (Vec<serde_json::Value>, String) {
    run_looks(scenario, slug, 1)
}

/// The records of `eyerac-eval run` over `looks` rounds of `scenario`'s
/// gaze script, and their text.
fn run_looks(scenario: &str, slug: &str, looks: u32) -> (Vec<serde_json::Value>, String) {
    let out = std::env::temp_dir().join(format!("eyerac-{slug}-{}", std::process::id()));
    std::fs::create_dir_all(&out).unwrap();
    let st = Command::new(binary("eyerac-eval"))
        .current_dir(repo_root())
        .args(["run", scenario, "--selections", &looks.to_string(), "--robot-task-s", "20", "--out"])
        .arg(&out)
        .status()
        .expect("eyerac-eval runs");
    assert!(st.success());
    let text = std::fs::read_to_string(out.join(format!("{slug}.records.jsonl"))).unwrap();
    std::fs::remove_dir_all(&out).unwrap();
    (text.lines().map(|l| serde_json::from_str(l).unwrap()).collect(), text)
}

/// `eyerac-eval <args> --out <a fresh folder>`, which must succeed: its
/// `summary.json` and its output (the folder removed).
fn eval_summary(args: &[&str], slug: &str) -> (serde_json::Value, String) {
    let out = std::env::temp_dir().join(format!("eyerac-{slug}-{}", std::process::id()));
    std::fs::create_dir_all(&out).unwrap();
    let o = Command::new(binary("eyerac-eval")).current_dir(repo_root()).args(args).arg("--out").arg(&out).output().unwrap();
    let text = format!("{}{}", String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr));
    assert!(o.status.success(), "eyerac-eval {args:?} failed:\n{text}");
    let summary = serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    std::fs::remove_dir_all(&out).unwrap();
    (summary, text)
}

/// The binaries `eyerac-eval run` starts the embedded chain with: each
/// built (`binary` fails naming the one missing).
fn embedded_chain_binaries() {
    for bin in ["eyerac-eval", "eyerac-eval-recorder", "eyerac-pupil-capture-sim", "eyerac-robot-camera-sim", "eyerac-localizer"] {
        binary(bin);
    }
}

/// `eyerac-eval <args> --out <out>`, which must succeed, over N selections
/// unless `args` says how many.
fn eval(args: &[&str], out: &std::path::Path) -> String {
    let n = if args.contains(&"--selections") { vec![] } else { vec!["--selections".to_string(), N.to_string()] };
    let o = Command::new(binary("eyerac-eval")).args(args).args(n).arg("--out").arg(out).current_dir(repo_root()).output().unwrap();
    let text = format!("{}{}", String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr));
    assert!(o.status.success(), "eyerac-eval {args:?} failed:\n{text}");
    text
}

#[test]
fn the_dataflow_and_the_library_in_process_take_the_same_decisions() {
    let _dataflow = one_dataflow_at_a_time();
    embedded_chain_binaries();
    let out = std::env::temp_dir().join(format!("eyerac-eval-modes-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    for (scenario, slug) in [("scenarios/su1.yml", "su1"), ("scenarios/su3-2.yml", "su3-2")] {
        let log = eval(&["run", scenario], &out);
        // In process over twice the looks: the dataflow may miss the first
        // looks while its nodes start (three on a slow machine), and its N
        // selections are then later looks of the same script.
        let n_in_process = (2 * N).to_string();
        eval(&["in-process", scenario, "--sweep", "0.4", "--selections", &n_in_process], &out);
        let dataflow = outcomes(&out.join(format!("{slug}.outcomes.csv")));
        let library = outcomes(&out.join(format!("{slug}.in-process.outcomes.csv")));
        assert_eq!(dataflow.len(), N, "{scenario}: the dataflow made {} of {N} selections\n{log}", dataflow.len());
        // Which scripted look each selection belongs to.
        let path = repo_root().join(scenario);
        let looks = look_times(&Scenario::load(&path, &repo_root_of(&path)).unwrap(), 3 * N);
        let look_of = |t: f64| looks.iter().position(|&m| (m - t).abs() < 1.5);
        let by_look = |rows: &[Row]| rows.iter().filter_map(|r| Some((look_of(r.0)?, r.clone()))).collect::<std::collections::BTreeMap<_, _>>();
        let (d, l) = (by_look(&dataflow), by_look(&library));
        let both: Vec<usize> = d.keys().filter(|k| l.contains_key(k)).copied().collect();
        assert!(both.len() >= N - 2, "{scenario}: looks selected in both modes: {both:?}\ndataflow {dataflow:?}\nin process {library:?}");
        for k in both {
            let (d, l) = (&d[&k], &l[&k]);
            assert_eq!((&d.1, &d.2), (&l.1, &l.2), "{scenario}: look {k}: the same task and pictogram in both modes");
            if d.4 && l.4 {
                assert_eq!(d.3, l.3, "{scenario}: look {k} ({}) sent to different objects", d.1);
            }
        }
        // Every goal sent is what the user meant, in both modes (the truth
        // says whose card was looked at; SU3-2's table has no such object).
        let wrong: Vec<&Row> = dataflow.iter().chain(&library).filter(|o| o.4 && !o.5).collect();
        assert!(wrong.is_empty(), "{scenario}: goals not for the object and task the user meant: {wrong:?}");
        if slug == "su3-2" {
            assert!(dataflow.iter().chain(&library).all(|o| !o.4), "{scenario}: a send where nothing is the user's object: {dataflow:?} {library:?}");
        }
    }
    let _ = std::fs::remove_dir_all(&out);
}

/// `in-process --trained-objects`: the robot's boxes from the shipped
/// object model, in the run and its sweep; the case's summary says so,
/// and nothing it sends is for another object.
#[test]
fn in_process_with_the_trained_object_model_says_so_and_sends_nothing_wrong() {
    let _cores = one_dataflow_at_a_time();
    let out = std::env::temp_dir().join(format!("eyerac-in-process-trained-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    eval(&["in-process", "scenarios/su1.yml", "--trained-objects", "--sweep", "0.4"], &out);
    let s: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(out.join("su1.in-process.json")).unwrap()).unwrap();
    assert!(s["detector"].as_str().unwrap().starts_with("objects: trained, models/objects.onnx"), "{s}");
    assert_eq!(s["summary"]["false_sends"].as_u64(), Some(0), "{s}");
    assert_eq!(s["sweep"][0]["selections"].as_u64(), s["summary"]["measurements"].as_u64(), "{s}");
    let _ = std::fs::remove_dir_all(&out);
}

/// Two tea boxes alike, "pick" on one, "place" on the other
/// (scenarios/regressions/a-twin-with-another-tasks-card.yml): a look at
/// "pick" whose cutout showed no card's frame (the finder missed it until
/// it searched the ink closed) was decided by the matches, which verify
/// on the twin as well and place the card on its "place" card. Through the chain in process (the frames and cutouts of
/// the random-scene run that sent it there, before the card found by its
/// frame at the placement refused it): nothing sent to the twin.
#[test]
fn a_look_at_one_of_two_twins_is_never_sent_to_the_twin_carrying_another_task() {
    let _cores = one_dataflow_at_a_time();
    let out = std::env::temp_dir().join(format!("eyerac-twin-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    eval(&["in-process", "scenarios/regressions/a-twin-with-another-tasks-card.yml", "--selections", "20", "--sweep", "0.4"], &out);
    let csv = std::fs::read_to_string(out.join("a-twin-with-another-tasks-card.in-process.outcomes.csv")).unwrap();
    let s: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(out.join("a-twin-with-another-tasks-card.in-process.json")).unwrap()).unwrap();
    assert_eq!(s["summary"]["false_sends"].as_u64(), Some(0), "{csv}");
    assert!(s["summary"]["sent"].as_u64().unwrap() >= 3, "{csv}");
    // No look at the "pick" twin (o2) is matched to the "place" one (o1).
    // (Its cutout's card, missed before the finder searched the ink closed,
    // is found now: the pictogram's features are masked and the twin is
    // refused on its matches, before the placement's "shows another
    // pictogram (face …)" rule is reached.)
    for row in csv.lines().skip(1) {
        let cols: Vec<&str> = row.split(',').collect();
        if cols[3] == "o2" {
            assert_ne!(cols[5], "o1", "a look at o2 matched to its twin: {row}");
        }
    }
    let _ = std::fs::remove_dir_all(&out);
}

/// A "place" card on a hairbrush (o7) and on a book (o3), the hairbrush's
/// seen too poorly by the robot to be the book's card's rival
/// (scenarios/regressions/a-card-alike-seen-too-poorly.yml): the sixth look,
/// at the hairbrush, was chosen by the book's card and stopped only by the
/// localizer. Through the chain in process: no look matched to another
/// object than the one looked at (the cutout's matches, verified on the
/// hairbrush more than on the book, refuse the book's card), and the
/// twelfth look, chosen right, still sent.
#[test]
fn a_card_alike_on_another_object_is_not_chosen_where_the_matches_verify_on_the_one_looked_at() {
    let rows = looks_in_process("a-card-alike-seen-too-poorly", 12);
    no_look_matched_elsewhere(&rows);
    assert!(rows.iter().any(|r| r["intended"] == "o7" && r["sent"] == "true"), "no look at the hairbrush sent:\n{rows:?}");
}

/// A "place" card on a plate (o0) and on a spoon (o1), the spoon's hidden
/// from the robot
/// (scenarios/regressions/a-card-alike-in-doubt-where-the-one-looked-at-is-hidden.yml):
/// four of five looks at the spoon were sent to the plate, its card's
/// surround 0.36–0.39 (limit 0.40), its box holding 2 of the cutout's
/// matches. Through the chain in process: no look matched to another
/// object than the one looked at (a card in doubt needs its object's
/// matches), and the looks at the plate still sent.
#[test]
fn a_card_alike_in_doubt_is_not_chosen_where_its_object_does_not_match() {
    let rows = looks_in_process("a-card-alike-in-doubt-where-the-one-looked-at-is-hidden", 10);
    no_look_matched_elsewhere(&rows);
    assert!(rows.iter().filter(|r| r["intended"] == "o0").all(|r| r["sent"] == "true"), "a look at the plate not sent:\n{rows:?}");
}

/// A "place" card on a tea box (o3) hidden from the robot behind a lamp,
/// and one alike on the water bottle, which the robot sees
/// (scenarios/regressions/a-card-alike-beside-the-hidden-one-looked-at.yml):
/// 5 of 10 looks at the tea box were sent to the bottle, its card's
/// surround 0.29 (under the bound of doubt, then 0.30) or 0.35–0.36 with
/// 6–7 inliers on the bottle. The bound at 0.20 refuses the two at 0.29;
/// the three others are "confirmed" by matches on the bottle's card's
/// frame: not counting those (`MATCH_ROBOT_CARD_MARGIN`, off by default)
/// refuses two more, and one is still sent by chance matches on the bottle
/// itself (docs/matcher.md, "A card's frame is no object's own"), so this
/// states the open case, run with `--ignored`.
#[test]
#[ignore = "open: a card alike confirmed by matches on its card's frame while the card looked at is hidden (3 of 10 looks sent to the bottle)"]
fn a_card_alike_where_the_one_looked_at_is_hidden_is_never_sent() {
    let rows = looks_in_process("a-card-alike-beside-the-hidden-one-looked-at", 10);
    no_look_matched_elsewhere(&rows);
}

/// The outcomes of `selections` looks at the regression scenario `name`,
/// through the chain in process, each row by its column names.
fn looks_in_process(name: &str, selections: usize) -> Vec<std::collections::HashMap<String, String>> {
    let _cores = one_dataflow_at_a_time();
    let out = std::env::temp_dir().join(format!("eyerac-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    eval(&["in-process", &format!("scenarios/regressions/{name}.yml"), "--selections", &selections.to_string()], &out);
    let csv = std::fs::read_to_string(out.join(format!("{name}.in-process.outcomes.csv"))).unwrap();
    let _ = std::fs::remove_dir_all(&out);
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    // The columns read here come before the free-text rejection.
    let rows: Vec<_> = lines.map(|l| header.iter().zip(l.split(',')).map(|(h, v)| (h.to_string(), v.to_string())).collect()).collect();
    assert_eq!(rows.len(), selections, "{csv}");
    rows
}

/// No look was matched to another object than the one looked at.
fn no_look_matched_elsewhere(rows: &[std::collections::HashMap<String, String>]) {
    for row in rows {
        assert!(row["matched"].is_empty() || row["matched"] == row["intended"], "a look at {} matched to {}:\n{rows:?}", row["intended"], row["matched"]);
    }
}

/// The random-scene benchmark's smoke version (the full one is a command
/// of tens of minutes): one generated table of the tune range and one
/// where the robot sees another table, a few selections each. Whatever it
/// sends on its own table is the object looked at; on the other table it
/// sends nothing; the summary names its fields.
#[test]
fn random_scenes_smoke_sends_nothing_wrong_and_writes_its_summary() {
    let _cores = one_dataflow_at_a_time();
    let s = random_scenes_smoke("truth", &[]);
    assert!(s["detector"].as_str().unwrap().starts_with("scene-truth"));
    // The same with the robot's boxes from the shipped object model.
    let s = random_scenes_smoke("trained", &["--trained-objects"]);
    assert!(s["detector"].as_str().unwrap().starts_with("objects: trained, models/objects.onnx at confidence"), "{s}");
}

/// `eyerac-eval random-scenes` on the tune range's first table and one
/// other table, 6 selections each, with `extra` arguments: its summary,
/// checked for what must hold whatever the detector.
fn random_scenes_smoke(name: &str, extra: &[&str]) -> serde_json::Value {
    let out = std::env::temp_dir().join(format!("eyerac-random-scenes-{name}-{}", std::process::id()));
    let st = Command::new(binary("eyerac-eval"))
        .current_dir(repo_root())
        .args(["random-scenes", "--seeds", "random-scenes-tune", "--scenes", "1", "--other-tables", "1", "--selections", "6"])
        .args(extra)
        .arg("--out")
        .arg(&out)
        .status()
        .expect("eyerac-eval runs");
    assert!(st.success());
    let s: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    for k in ["scenes", "selections", "sent_pct_p10", "sent_pct_median", "success_pct", "false_sends", "wrong_matches", "robot_sees_card_pct", "sent_pct_of_seen_median", "matcher_ms_p50", "detector"]
    {
        assert!(s.get(k).is_some(), "summary has {k}: {s}");
    }
    assert_eq!((s["scenes"].as_u64(), s["other_table_scenes"].as_u64()), (Some(1), Some(1)), "{s}");
    assert!(s["selections"].as_u64().unwrap() >= 4, "{s}");
    assert_eq!(s["false_sends"].as_u64(), Some(0), "{s}");
    assert_eq!(s["other_table_sends"].as_u64(), Some(0), "{s}");
    std::fs::remove_dir_all(&out).unwrap();
    s
}

/// The natural-viewing benchmark's smoke version (the full one is an hour
/// of viewing): two minutes at one table of the tune range. Its summary
/// names its fields, and the intended selections are told apart from the
/// rest (at least one intended act, scored).
#[test]
fn natural_viewing_smoke_writes_its_summary() {
    let _cores = one_dataflow_at_a_time();
    let out = std::env::temp_dir().join(format!("eyerac-natural-viewing-{}", std::process::id()));
    let st = Command::new(binary("eyerac-eval"))
        .current_dir(repo_root())
        .args(["natural-viewing", "--seeds", "natural-viewing-tune", "--scenes", "1", "--minutes", "2", "--out"])
        .arg(&out)
        .status()
        .expect("eyerac-eval runs");
    assert!(st.success());
    let s: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    for k in ["viewing_minutes", "unintended_selections_per_10min", "unintended_sends", "intended_selected_pct", "intended_time_to_sent_s_p50", "intended_time_to_sent_s_p95", "selection_rule"] {
        assert!(s.get(k).is_some(), "summary has {k}: {s}");
    }
    assert_eq!(s["scenes"].as_u64(), Some(1), "{s}");
    assert!(s["viewing_minutes"].as_f64().unwrap() >= 2.0, "{s}");
    assert!(s["intended_looks"].as_u64().unwrap() >= 2, "{s}");
    std::fs::remove_dir_all(&out).unwrap();
}

/// The stop pictogram through the real dataflow (`eyerac-eval run`, the
/// embedded default under dora): a look at the cup's drink card starts a
/// goal the arm takes 20 s over; the next look, at the stop card, sends
/// the gaze cursor's GoalCancel across dora to the arm, which halts that
/// very goal (its id) long before it could finish; nothing else runs.
#[test]
fn a_stop_look_through_the_dataflow_halts_the_running_goal() {
    let _dataflow = one_dataflow_at_a_time();
    let (recs, text) = run_one_look("scenarios/stop.yml", "stop");
    let goals: Vec<&serde_json::Value> = recs.iter().filter(|r| r["kind"] == "goal").collect();
    assert_eq!(goals.len(), 1, "{text}");
    let goal_id = format!("selection-{}", goals[0]["selection_id"]);
    assert_eq!(goals[0]["task"], "drink");
    let statuses: Vec<(&str, &str, f64)> = recs.iter().filter(|r| r["kind"] == "status").map(|r| (r["goal_id"].as_str().unwrap(), r["status"].as_str().unwrap(), r["rx"].as_f64().unwrap())).collect();
    // A stop look with nothing of its own running (the dataflow missed
    // the first look) cancels all: "*", "nothing running".
    assert!(statuses.iter().all(|s| s.0 == goal_id || (s.0 == "*" && s.1 == "canceled")), "only the drink goal, and stops: {statuses:?}");
    let executing = statuses.iter().find(|s| s.1 == "executing").expect("it ran").2;
    let canceled = statuses.iter().find(|s| s.0 == goal_id && s.1 == "canceled").unwrap_or_else(|| panic!("never cancelled: {text}")).2;
    assert!(!statuses.iter().any(|s| s.1 == "succeeded"), "{statuses:?}");
    assert!(canceled - executing < 15.0, "halted {:.1} s after it started, of its 20 s", canceled - executing);
    let msg = recs.iter().find(|r| r["kind"] == "status" && r["status"] == "canceled" && r["goal_id"] == goal_id.as_str()).unwrap()["message"].as_str().unwrap().to_string();
    assert!(msg.contains("stop pictogram"), "{msg}");
}

/// The stop that needs no card, through the real dataflow: a look at the
/// cup's drink card starts a goal the arm takes 20 s over; then the user
/// shuts their eyes (gaze confidence near 0, scenarios/eyes-closed.yml)
/// for 2.5 s. After the gaze cursor's 1.5 s its GoalCancel crosses dora
/// and the arm halts that very goal; nothing succeeds.
#[test]
fn eyes_shut_through_the_dataflow_halt_the_running_goal() {
    let _dataflow = one_dataflow_at_a_time();
    // Two rounds of the script: a look the matcher refuses (nothing sent,
    // nothing to halt) leaves the other to make a goal.
    let (recs, text) = run_looks("scenarios/eyes-closed.yml", "eyes-closed", 2);
    let goals: Vec<&serde_json::Value> = recs.iter().filter(|r| r["kind"] == "goal").collect();
    assert!(!goals.is_empty(), "no look of two made a goal: {text}");
    let statuses: Vec<(&str, &str, &str)> =
        recs.iter().filter(|r| r["kind"] == "status").map(|r| (r["goal_id"].as_str().unwrap(), r["status"].as_str().unwrap(), r["message"].as_str().unwrap_or(""))).collect();
    assert!(!statuses.iter().any(|s| s.1 == "succeeded"), "{statuses:?}");
    // A dataflow that missed a look's start (its Pupil source still
    // connecting) sees that look's eyes shut with nothing of its own
    // running: it cancels all the same ("*", "nothing running").
    let ids: Vec<String> = goals.iter().map(|g| format!("selection-{}", g["selection_id"])).collect();
    for (g, goal_id) in goals.iter().zip(&ids) {
        assert_eq!(g["task"], "drink", "{text}");
        let cancel = statuses.iter().find(|s| s.0 == goal_id && s.1 == "canceled").unwrap_or_else(|| panic!("{goal_id} never cancelled: {text}"));
        assert!(cancel.2.contains("eyes closed"), "{cancel:?}");
    }
    assert!(statuses.iter().all(|s| ids.iter().any(|id| id == s.0) || (s.0 == "*" && s.1 == "canceled")), "only the drink goals, and stops: {statuses:?}");
}

/// The fault matrix's short version (`eyerac-eval faults`; the whole one
/// is a command, docs/reliability.md): the gaze cursor killed while the
/// arm works halts the arm on its own (no heartbeat); the localizer
/// killed leaves the stop look working, and comes back. No wrong goal.
#[test]
fn fault_matrix_smoke_the_arm_halts_or_the_stop_look_works_and_nothing_wrong_is_sent() {
    let _dataflow = one_dataflow_at_a_time();
    let (s, _) = eval_summary(&["faults", "--nodes", "gaze-cursor,localizer"], "faults");
    for k in ["faults_injected", "wrong_goals", "stop_latency_ms_max", "fuzz_messages", "panics", "soak_minutes", "soak_passed"] {
        assert!(s.get(k).is_some(), "summary has {k}: {s}");
    }
    assert_eq!((s["faults_injected"].as_u64(), s["faults_passed"].as_u64(), s["wrong_goals"].as_u64()), (Some(2), Some(2), Some(0)), "{s}");
    let cursor = &s["trials"][0];
    assert!(cursor["outcome"].as_str().unwrap().contains("no heartbeat") && cursor["halt_after_kill_s"].as_f64().unwrap() <= 0.6, "{cursor}");
    assert!(s["trials"][1]["next_goal_after_kill_s"].as_f64().is_some(), "the localizer came back: {s}");
}

/// The arm benchmark's short version (`eyerac-eval arm`; the committed
/// figures come from `--selections 6`, reports/arm): two looks per case
/// through the embedded default and its OpenArm stack (with one, a look
/// the matcher refused in both reachable cases left nothing to reach,
/// once under the full test run's load). Every goal whose
/// object is within reach ends with the hand within 2 cm; nothing out of
/// reach is reached; the stop look's cancel stills the hand within 200 ms.
#[test]
fn arm_benchmark_smoke_reaches_what_is_in_reach_and_stops_on_the_stop_look() {
    let _dataflow = one_dataflow_at_a_time();
    let (s, text) = eval_summary(&["arm", "--selections", "2"], "arm");
    for k in ["goals_sent", "reached_within_2cm", "refused_unreachable", "cancel_stop_ms_max", "packages"] {
        assert!(s.get(k).is_some(), "summary has {k}: {s}");
    }
    let reachable = s["reachable_goals"].as_u64().unwrap();
    assert!(reachable >= 1, "no goal within reach was sent: {text}");
    assert_eq!(s["reachable_reached_within_2cm"].as_u64(), Some(reachable), "{text}");
    for g in s["goals"].as_array().unwrap() {
        assert!(!(g["truth_out_of_reach"].as_bool().unwrap() && g["final_status"] == "succeeded"), "reached what is out of reach: {g}");
    }
    let stop_ms = s["cancel_stop_ms_max"].as_f64().unwrap_or_else(|| panic!("no stop measured: {text}"));
    assert!(stop_ms <= 200.0, "hand still {stop_ms} ms after the cancel: {text}");
    assert!(s["packages"].as_array().unwrap().iter().any(|p| p.as_str().unwrap().starts_with("dora-openarm-kinematics==")), "{s}");
}

/// The whole chain through dora with the shipped models in place of the
/// simulators' scene truth (`--detectors trained`, the YOLO operators as
/// dataflow.yml declares them): the trained pictogram detector makes the
/// selections, the trained object detector gives the matcher its boxes,
/// and whatever is sent is the object the user looked at. (How many are
/// sent is not judged here: two cores also run both ray tracers.)
#[test]
fn trained_detectors_through_the_dataflow_select_and_send_nothing_wrong() {
    let _dataflow = one_dataflow_at_a_time();
    embedded_chain_binaries();
    let out = std::env::temp_dir().join(format!("eyerac-trained-detectors-{}", std::process::id()));
    let text = eval(&["run", "scenarios/su1.yml", "--detectors", "trained"], &out);
    let case: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(out.join("su1.json")).unwrap()).unwrap();
    let summary = &case["summary"];
    assert!(summary["measurements"].as_u64().unwrap() >= 3, "the trained pictogram detector made the selections: {summary}\n{text}");
    assert_eq!(summary["false_sends"], 0, "{summary}\n{text}");
    let detector = case["detector"].as_str().unwrap();
    assert!(detector.contains("models/pictograms.onnx") && detector.contains("models/objects.onnx"), "{detector}");
    let _ = std::fs::remove_dir_all(&out);
}

/// The latency benchmark's smoke run: the trained detectors at 15 fps, the
/// simulators serving frames cast ahead; it must print the breakdown and
/// write every figure its summary promises (the timings are not judged
/// here: a shared CI host says nothing about them). 15 fps, not the
/// report's 30: the machines CI draws differ 2.5× in speed, and on the
/// slow kind 30 fps fills both cores, so the object detector's boxes come
/// too late for the matcher and nothing is sent (docs/latency.md). Five
/// looks: SU1's third (the bottle) is refused with these models.
#[test]
fn the_latency_benchmark_breaks_decision_to_goal_down_and_writes_its_summary() {
    let _dataflow = one_dataflow_at_a_time();
    embedded_chain_binaries();
    let (summary, text) = eval_summary(&["latency", "scenarios/su1.yml", "--selections", "5", "--passes", "1", "--fps", "15"], "latency-smoke");
    assert!(text.contains("decision → goal") && text.contains("selection → match"), "the breakdown is printed:\n{text}");
    assert!(summary["decision_to_goal_ms"]["n"].as_u64().unwrap() >= 1, "a sent selection was timed: {summary}\n{text}");
    for key in ["p50", "p95", "p99"] {
        assert!(summary["decision_to_goal_ms"][key].as_f64().is_some_and(|v| v > 0.0), "{key}: {summary}");
    }
    assert_eq!(summary["false_sends"], 0, "{summary}\n{text}");
    assert_eq!(summary["fps"], 15.0);
    assert!(summary["detector"].as_str().unwrap().contains("models/objects.onnx"), "{summary}");
    assert!(summary["cpu_cores_used"].as_f64().unwrap() > 0.0 && summary["rss_mb_total"].as_f64().unwrap() > 0.0, "{summary}");
    assert!(summary["dropped_needed_frames"].is_u64() && summary["robot_frame_age_ms"]["n"].as_u64().unwrap() >= 1, "{summary}");
    let nodes = summary["nodes"].as_array().unwrap();
    for node in ["gaze-cursor", "matcher", "localizer", "yolo-objects", "pupil-capture-sim"] {
        assert!(nodes.iter().any(|n| n["node"] == node && n["cores"].as_f64().is_some()), "{node} costed: {nodes:?}");
    }
}
