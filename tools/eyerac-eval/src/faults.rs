//! The fault matrix: the embedded default on scenarios/stop.yml (a look at
//! the cup's drink card, then at the stop card, looped), one `dora run` per
//! fault. Once the drink goal executes (the arm takes `robot_task_s` over
//! it) one node is killed with SIGKILL, and what follows is read from the
//! recorder, which here takes the arm's own reports and the gaze cursor's
//! cancels:
//! - a node the stop look needs (Pupil Capture and its simulated pictogram
//!   detector, the Pupil source, the gaze cursor): the arm must halt on
//!   its own — within 0.5 s of the kill for the gaze cursor (its heartbeat
//!   stops), within the stop-path timeout + 0.5 s for the others (the
//!   cursor notices the silence, cancels and stops the heartbeat) — unless
//!   the node is back before the stop-path timeout (restart policy), when
//!   the next stop look must halt it as below;
//! - any other node: the next stop look must halt the arm, its GoalCancel
//!   → the arm's `canceled` within 0.5 s;
//! - the arm itself (its adapter): the motion's commands are gone with it;
//!   it must come back running nothing, and the gaze cursor must end the
//!   task it waited on;
//! - MuJoCo or the forward kinematics (the hand's pose): the adapter must
//!   stop commanding and give the goal up within 0.6 s, or the next stop
//!   look halt it; the IK (the commands) is as any other node;
//! - in every case no goal for anything but what the user looked at.
//!
//! Plain nodes come back by `restart_policy: on-failure`; a goal after the
//! kill shows the chain works again. Operator runtimes (gaze cursor,
//! matcher) are not restarted by dora 1.1 (docs/hot-swap.md).

use std::path::Path;
use std::time::{Duration, Instant};

use eyerac::schema::GoalState;
use eyerac_evaluation::Record;
use eyerac_sim::scene::scenario::{Scenario, repo_root_of};
use eyre::{bail, eyre};
use serde::Serialize;

use crate::{case_slug, dataflow_for, read_records, render_scale_of, score_case, start_dora};

/// Every node a fault is injected into, in order (the recorder is the
/// measurement, the live view is not in the evaluated dataflow).
pub const NODES: [&str; 12] =
    ["gaze-cursor", "pupil-source", "pupil-capture-sim", "matcher", "localizer", "robot-camera-sim", "arm", "openarm-ik", "openarm-mujoco", "openarm-fk", "feedback", "monitor"];

/// Nodes whose death leaves the adapter without the hand's pose: it must
/// stop commanding and give the goal up on its own.
fn on_hand_pose_path(node: &str) -> bool {
    matches!(node, "openarm-mujoco" | "openarm-fk")
}

/// Slack for the kill itself and the recorder's own hop, s.
const MEASURE_SLACK_S: f64 = 0.1;

#[derive(Debug, Clone, Serialize)]
pub struct Trial {
    pub node: String,
    /// What must hold for it (see the module comment).
    pub expectation: String,
    pub goal_id: String,
    /// The arm's terminal report of the goal running when the node died.
    pub outcome: String,
    /// Kill → that report, s.
    pub halt_after_kill_s: Option<f64>,
    /// The bound it had to meet, s.
    pub bound_s: f64,
    /// A stop look's GoalCancel, made as its dwell completed → the arm's
    /// `canceled` on the arm's clock, ms (where a stop look did it).
    pub stop_latency_ms: Option<f64>,
    /// Kill → the next goal the arm accepted (the chain works again), s.
    pub next_goal_after_kill_s: Option<f64>,
    pub goals: usize,
    pub wrong_goals: usize,
    pub passed: bool,
}

fn on_stop_path(node: &str) -> bool {
    matches!(node, "gaze-cursor" | "pupil-source" | "pupil-capture-sim")
}

/// `(rx, status, message, the arm's own time)` of every arm report on `goal_id`.
fn statuses<'a>(records: &'a [Record], goal_id: &str) -> Vec<(f64, &'a str, &'a str, f64)> {
    records
        .iter()
        .filter_map(|r| match r {
            Record::Status { rx, goal_id: g, status, message, at } if g == goal_id => Some((*rx, status.as_str(), message.as_str(), *at)),
            _ => None,
        })
        .collect()
}

/// A stop look's GoalCancel (made as its dwell completed, the cursor's
/// clock) → the arm's `canceled` (the arm's clock; one host here), ms.
fn stop_look_ms(cancel_at: Option<f64>, end: Option<(f64, &str, &str, f64)>) -> Option<f64> {
    match (cancel_at, end) {
        (Some(c), Some(e)) if e.1 == GoalState::Canceled.as_str() && e.2.contains("stop pictogram") => Some((e.3 - c) * 1e3),
        _ => None,
    }
}

/// One trial: start, wait for an executing goal, kill `node`, watch.
fn trial(root: &Path, scenario: &Path, node: &str, robot_task_s: f64, stop_path_timeout_s: f64, out: &Path) -> eyre::Result<Trial> {
    let mut s = Scenario::load(scenario, &repo_root_of(scenario)).map_err(|e| eyre!(e))?;
    let slug = format!("{}-{node}", case_slug(&s.spec.name));
    let record = out.join(format!("{slug}.records.jsonl"));
    let _ = std::fs::remove_file(&record);
    let fps = 10.0;
    let mut yaml = dataflow_for(root, scenario, fps, robot_task_s, &record, out, &slug, &[])?;
    s.render_scale = render_scale_of(&yaml).unwrap_or(1.0);
    // The recorder hears the arm itself (the localizer may be the one
    // killed) and the cursor's cancels.
    for n in yaml["nodes"].as_sequence_mut().into_iter().flatten() {
        if n["id"].as_str() == Some("eval-recorder") {
            n["inputs"]["goal_status"] = serde_yaml::from_str("{ source: arm/goal_status, queue_policy: backpressure }")?;
            n["inputs"]["cancel"] = serde_yaml::from_str("{ source: gaze-cursor/gaze-cursor/cancel, queue_policy: backpressure }")?;
            n["input_types"]["cancel"] = "eyerac/v1/GoalCancel".into();
        }
    }
    let log_path = out.join(format!("{slug}.log"));
    let (mut child, file, mut sampler) = start_dora(root, &yaml, &slug, 120.0, &log_path)?;
    let start = Instant::now();
    let executing = loop {
        if child.try_wait()?.is_some() || start.elapsed() > Duration::from_secs(90) {
            let _ = child.kill();
            let _ = std::fs::remove_file(&file);
            bail!("{node}: no goal executed before the fault (log {})", log_path.display());
        }
        sampler.sample();
        let recs = read_records(&record).unwrap_or_default();
        let running = recs.iter().find_map(|r| match r {
            Record::Status { goal_id, status, .. } if status == GoalState::Executing.as_str() => Some(goal_id.clone()),
            _ => None,
        });
        if let Some(g) = running {
            break g;
        }
        std::thread::sleep(Duration::from_millis(50));
    };
    sampler.sample();
    let pids = sampler.pids_of(node);
    if pids.is_empty() {
        let _ = child.kill();
        bail!("{node}: no process of it found to kill");
    }
    for pid in &pids {
        let _ = std::process::Command::new("kill").arg("-KILL").arg(pid.to_string()).status();
    }
    let killed_at = eyerac::clock::host_now();
    eprintln!("  {node}: killed {pids:?} while {executing} ran");
    // Watch: the goal's end, then the next goal (or give up).
    let watch = Instant::now();
    loop {
        sampler.sample();
        let recs = read_records(&record).unwrap_or_default();
        let ended = statuses(&recs, &executing).iter().any(|s| GoalState::parse(s.1).is_some_and(GoalState::is_terminal));
        let next = recs.iter().any(|r| matches!(r, Record::Status { goal_id, status, .. } if *goal_id != executing && status == GoalState::Accepted.as_str()));
        if (ended && next && watch.elapsed() > Duration::from_secs(2)) || watch.elapsed() > Duration::from_secs(16) || child.try_wait()?.is_some() {
            break;
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    let _ = std::process::Command::new("kill").arg("-INT").arg(child.id().to_string()).status();
    let stopping = Instant::now();
    while child.try_wait()?.is_none() {
        if stopping.elapsed() > Duration::from_secs(30) {
            let _ = child.kill();
        }
        std::thread::sleep(Duration::from_millis(200));
    }
    let _ = std::fs::remove_file(&file);
    let records = read_records(&record)?;
    let outcomes = score_case(&s, &records, fps)?;
    let goals = records.iter().filter(|r| matches!(r, Record::Goal { .. })).count();
    let wrong_goals = outcomes.iter().filter(|o| o.sent && !o.correct).count();
    let end = statuses(&records, &executing).into_iter().find(|s| GoalState::parse(s.1).is_some_and(GoalState::is_terminal));
    let next_goal_after_kill_s = records.iter().find_map(|r| match r {
        Record::Status { rx, goal_id, status, .. } if *goal_id != executing && status == GoalState::Accepted.as_str() && *rx > killed_at => Some(rx - killed_at),
        _ => None,
    });
    // The stop look's cancel of this goal (made when its dwell completed).
    let stop_cancel = records.iter().find_map(|r| match r {
        Record::Cancel { goal_id, reason, at, .. } if *goal_id == executing && reason == "stop pictogram" => Some(*at),
        _ => None,
    });
    let (expectation, bound_s, outcome, halt_after_kill_s, stop_latency_ms, passed);
    match node {
        "arm" => {
            // The arm's process is the motion: gone with it. It must come
            // back running nothing, and the cursor must not wait for it.
            expectation = "the arm process (the motion) dies with the kill; restarted idle; the gaze cursor ends the task it waited on".to_string();
            bound_s = 0.0;
            let ended_by_cursor = records.iter().any(|r| matches!(r, Record::Cancel { goal_id, .. } if *goal_id == executing));
            outcome = if ended_by_cursor { "killed; the cursor cancelled the forgotten goal".into() } else { "killed; the cursor never ended the task".into() };
            halt_after_kill_s = Some(0.0);
            stop_latency_ms = None;
            passed = ended_by_cursor && next_goal_after_kill_s.is_some();
        }
        n if on_hand_pose_path(n) => {
            // The adapter's hand-pose timeout (0.5 s) and its 20 ms tick.
            bound_s = 0.6;
            expectation = format!("the arm's hand pose stops: the adapter stops commanding and gives the goal up within {bound_s:.1} s, or the next stop look halts it within 0.5 s");
            outcome = end.map_or("still running".into(), |e| format!("{}: {}", e.1, e.2));
            halt_after_kill_s = end.map(|e| e.3 - killed_at);
            stop_latency_ms = stop_look_ms(stop_cancel, end);
            passed = halt_after_kill_s.is_some_and(|h| h <= bound_s + MEASURE_SLACK_S) || stop_latency_ms.is_some_and(|ms| ms <= 500.0);
        }
        n if on_stop_path(n) => {
            bound_s = if n == "gaze-cursor" { 0.5 } else { stop_path_timeout_s + 0.5 };
            expectation =
                format!("the stop look cannot work: the arm halts on its own within {bound_s:.1} s, or, the node back within the stop-path timeout, the next stop look halts it within 0.5 s");
            outcome = end.map_or("still running".into(), |e| format!("{}: {}", e.1, e.2));
            halt_after_kill_s = end.map(|e| e.3 - killed_at);
            stop_latency_ms = stop_look_ms(stop_cancel, end);
            passed = halt_after_kill_s.is_some_and(|h| h <= bound_s + MEASURE_SLACK_S) || stop_latency_ms.is_some_and(|ms| ms <= 500.0);
        }
        _ => {
            bound_s = 0.5;
            expectation = "the stop path is up: the next stop look halts the arm, cancel → canceled within 0.5 s".into();
            outcome = end.map_or("still running".into(), |e| format!("{}: {}", e.1, e.2));
            halt_after_kill_s = end.map(|e| e.3 - killed_at);
            stop_latency_ms = stop_look_ms(stop_cancel, end);
            passed = stop_latency_ms.is_some_and(|ms| ms <= 1e3 * bound_s);
        }
    }
    Ok(Trial {
        node: node.into(),
        expectation,
        goal_id: executing,
        outcome,
        halt_after_kill_s,
        bound_s,
        stop_latency_ms,
        next_goal_after_kill_s,
        goals,
        wrong_goals,
        passed: passed && wrong_goals == 0,
    })
}

#[derive(Serialize)]
struct Summary {
    faults_injected: usize,
    faults_passed: usize,
    wrong_goals: usize,
    /// The longest stop: a stop look's GoalCancel → the arm's `canceled`, ms.
    stop_latency_ms_max: Option<f64>,
    /// Messages the fuzz through dora sent (`eyerac-eval fuzz`, its
    /// reports/fuzz/summary.json), where it was run; its panics are in
    /// `panics`. The in-process suite: crates/eyerac-evaluation/tests/fuzz.rs.
    fuzz_messages: Option<u64>,
    panics: usize,
    soak_minutes: Option<f64>,
    soak_passed: Option<bool>,
    trials: Vec<Trial>,
    command: String,
    commit: String,
}

pub fn run(root: &Path, scenario: &Path, nodes: &[String], robot_task_s: f64, out: &Path) -> eyre::Result<()> {
    std::fs::create_dir_all(out.join("runs"))?;
    let runs = out.join("runs").canonicalize()?;
    let stop_path_timeout_s = eyerac::gaze_cursor::CursorConfig::default().stop_path_timeout_s;
    let mut trials = Vec::new();
    for node in nodes {
        if !NODES.contains(&node.as_str()) {
            bail!("--nodes: {node:?} is not one of {NODES:?}");
        }
        eprintln!("fault: SIGKILL {node} during a running task");
        let t = trial(root, scenario, node, robot_task_s, stop_path_timeout_s, &runs)?;
        eprintln!(
            "  {node}: {} — halt {} after the kill (bound {:.1} s), stop latency {}, next goal {}, wrong goals {}: {}",
            t.outcome,
            t.halt_after_kill_s.map_or("never".into(), |h| format!("{h:.2} s")),
            t.bound_s,
            t.stop_latency_ms.map_or("—".into(), |ms| format!("{ms:.1} ms")),
            t.next_goal_after_kill_s.map_or("none".into(), |s| format!("{s:.1} s later")),
            t.wrong_goals,
            if t.passed { "PASS" } else { "FAIL" }
        );
        trials.push(t);
    }
    let panics: usize = std::fs::read_dir(&runs)?
        .flatten()
        .filter(|e| e.path().extension().is_some_and(|x| x == "log"))
        .map(|e| std::fs::read_to_string(e.path()).unwrap_or_default().matches("panicked at").count())
        .sum();
    let stop_latency_ms_max = trials.iter().filter_map(|t| t.stop_latency_ms).reduce(f64::max);
    // The soak's verdict, where one was run (`eyerac-eval soak`).
    let soak: Option<serde_json::Value> = std::fs::read_to_string(root.join("reports/soak/summary.json")).ok().and_then(|t| serde_json::from_str(&t).ok());
    // The fuzz through dora's, where one was run (`eyerac-eval fuzz`).
    let fuzz: Option<serde_json::Value> = std::fs::read_to_string(root.join("reports/fuzz/summary.json")).ok().and_then(|t| serde_json::from_str(&t).ok());
    let panics = panics + fuzz.as_ref().and_then(|v| v["panics"].as_u64()).unwrap_or(0) as usize;
    let summary = Summary {
        faults_injected: trials.len(),
        faults_passed: trials.iter().filter(|t| t.passed).count(),
        wrong_goals: trials.iter().map(|t| t.wrong_goals).sum(),
        stop_latency_ms_max,
        fuzz_messages: fuzz.as_ref().and_then(|v| v["messages"].as_u64()),
        panics,
        soak_minutes: soak.as_ref().and_then(|v| v["minutes"].as_f64()),
        soak_passed: soak.as_ref().and_then(|v| v["passed"].as_bool()),
        trials,
        command: std::env::args().collect::<Vec<_>>().join(" "),
        commit: crate::commit_of(root),
    };
    std::fs::write(out.join("summary.json"), serde_json::to_string_pretty(&summary)?)?;
    let mut md = String::from("# Fault matrix\n\n");
    md += &format!(
        "`{}` at {}; one `dora run` of scenarios/stop.yml per fault, the node SIGKILLed while the arm executes the drink goal. Halt after kill: the kill → the arm's report of the halt, on its clock; stop latency: the stop look's GoalCancel, made as its dwell completed → the arm's `canceled`, on its clock.\n\n",
        summary.command, summary.commit
    );
    md += "| node killed | must hold | the running goal | halt after kill | stop latency | next goal | wrong goals | |\n|---|---|---|---|---|---|---|---|\n";
    for t in &summary.trials {
        md += &format!(
            "| {} | {} | {} | {} | {} | {} | {} | {} |\n",
            t.node,
            t.expectation,
            t.outcome,
            t.halt_after_kill_s.map_or("never".into(), |h| format!("{h:.2} s")),
            t.stop_latency_ms.map_or("—".into(), |ms| format!("{ms:.1} ms")),
            t.next_goal_after_kill_s.map_or("none".into(), |s| format!("{s:.1} s")),
            t.wrong_goals,
            if t.passed { "pass" } else { "**FAIL**" }
        );
    }
    md += &format!("\n{} of {} faults passed; wrong goals {}; panics in the logs {}.\n", summary.faults_passed, summary.faults_injected, summary.wrong_goals, summary.panics);
    std::fs::write(out.join("report.md"), md)?;
    eprintln!("fault matrix: {} of {} passed, {} wrong goals → {}", summary.faults_passed, summary.faults_injected, summary.wrong_goals, out.join("summary.json").display());
    if summary.faults_passed < summary.faults_injected || summary.wrong_goals > 0 {
        bail!("the fault matrix failed (see {})", out.join("report.md").display());
    }
    Ok(())
}
