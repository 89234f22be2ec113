//! The arm through the whole chain: the embedded default (its OpenArm
//! stack, MuJoCo headless) on three cases, each a `dora run`:
//! - SU1: every look a card on an object within the arm's reach; each
//!   goal must end with the hand within 2 cm of the goal's target (a
//!   refusal counts as a miss unless the object's true centre is beyond
//!   the arm's reach);
//! - arm-reach: the bottle at the table's far end, beyond reach: its goal
//!   must be refused as unreachable, and the user told by a cue;
//! - stop: the stop card looked at while the hand moves (the arm slowed
//!   to 5 cm/s so the look comes mid-motion): the hand must be still
//!   within 200 ms of the cancel message (the cursor's timestamp → the
//!   first arm state, from forward kinematics, that is not moving).
//!
//! Figures to OUT/summary.json; each case's records and log beside it.

use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

use eyerac::robot::openarm::OpenArmConfig;
use eyerac::schema::{GoalState, selection_of_goal};
use eyerac_evaluation::{Record, answered};
use eyerac_sim::scene::scenario::{Scenario, repo_root_of};
use eyre::{Context, eyre};
use serde::Serialize;

use crate::{case_slug, commit_of, dataflow_for, read_records, render_scale_of, start_dora};

pub struct Plan<'a> {
    pub root: &'a Path,
    /// Selections per case (the stop case: its own two looks, once).
    pub selections: usize,
    pub out: &'a Path,
}

/// One goal the localizer sent, and what the arm made of it.
#[derive(Debug, Clone, Serialize)]
pub struct GoalOutcome {
    pub case: String,
    pub goal_id: String,
    pub task: String,
    pub target_m: [f64; 3],
    /// The object under the matched box, and whether its true centre is
    /// beyond the arm's reach (the adapter's own reach check, on the truth).
    pub object: Option<String>,
    pub truth_out_of_reach: bool,
    pub final_status: String,
    pub message: String,
    /// The first arm state after `succeeded`: where the hand ended.
    pub hand_m: Option<[f64; 3]>,
    pub error_cm: Option<f64>,
    /// The user was told of the refusal (a cue for this selection after it).
    pub cued: bool,
}

#[derive(Debug, Serialize)]
pub struct Summary {
    pub goals_sent: usize,
    pub reached_within_2cm: usize,
    /// Of the goals whose object is within reach: reached within 2 cm / all.
    pub reachable_goals: usize,
    pub reachable_reached_within_2cm: usize,
    pub reached_share: f64,
    pub refused_unreachable: usize,
    /// Refused as unreachable, and the truth agrees.
    pub refused_unreachable_truly_out_of_reach: usize,
    pub refused_unreachable_cued: usize,
    pub cancels: usize,
    /// cancel message → still hand, ms, per cancel of a moving hand.
    pub cancel_stop_ms: Vec<f64>,
    pub cancel_stop_ms_max: Option<f64>,
    pub packages: Vec<String>,
    pub base_from_arm: String,
    pub goals: Vec<GoalOutcome>,
    pub command: String,
    pub commit: String,
}

/// The arm's placement and reach as the embedded default configures its
/// adapter.
fn arm_config(yaml: &serde_yaml::Value) -> eyre::Result<(OpenArmConfig, String)> {
    let node = yaml["nodes"].as_sequence().into_iter().flatten().find(|n| n["id"].as_str() == Some("arm")).ok_or_else(|| eyre!("the embedded default has no `arm` node"))?;
    let placement = node["env"]["OPENARM_BASE_FROM_ARM"].as_str().unwrap_or("0,0,0,0,0,0").to_string();
    let base_from_arm = eyerac::transforms::parse_pose6(&placement).map_err(|e| eyre!("OPENARM_BASE_FROM_ARM: {e}"))?;
    let mut cfg = OpenArmConfig { base_from_arm, ..OpenArmConfig::default() };
    if let Some(r) = node["env"]["OPENARM_MAX_REACH_M"].as_str() {
        cfg.max_reach_m = r.parse().wrap_err("OPENARM_MAX_REACH_M")?;
    }
    Ok((cfg, placement))
}

/// The pinned packages of the arm stack (its requirements file).
fn packages(root: &Path) -> eyre::Result<Vec<String>> {
    let text = std::fs::read_to_string(root.join("nodes/openarm-adapter/openarm-stack.txt"))?;
    Ok(text.lines().map(str::trim).filter(|l| !l.is_empty() && !l.starts_with('#')).take(8).map(String::from).collect())
}

/// Runs `scenario` through dora until `n` selections are answered (or
/// `max_s`), with the recorder also on the arm's states, cues and cancels.
fn run_case(plan: &Plan, scenario: &Path, n: usize, extra: &[(String, String, String)], max_s: f64) -> eyre::Result<(Scenario, Vec<Record>, serde_yaml::Value)> {
    let mut s = Scenario::load(scenario, &repo_root_of(scenario)).map_err(|e| eyre!(e))?;
    let slug = format!("arm-{}", case_slug(&s.spec.name));
    let record = plan.out.join(format!("{slug}.records.jsonl"));
    let _ = std::fs::remove_file(&record);
    // A 2 s task at the target: the next look then finds the arm free.
    let mut yaml = dataflow_for(plan.root, scenario, 10.0, 2.0, &record, plan.out, &slug, extra)?;
    s.render_scale = render_scale_of(&yaml).unwrap_or(1.0);
    for node in yaml["nodes"].as_sequence_mut().into_iter().flatten() {
        if node["id"].as_str() == Some("eval-recorder") {
            for (input, source, ty, queue) in [
                ("arm_state", "arm/arm_state", "eyerac/v1/ArmState", "queue_size: 64, queue_policy: drop_oldest"),
                ("cue", "gaze-cursor/gaze-cursor/cue", "eyerac/v1/Cue", "queue_policy: backpressure"),
                ("cancel", "gaze-cursor/gaze-cursor/cancel", "eyerac/v1/GoalCancel", "queue_policy: backpressure"),
            ] {
                node["inputs"][input] = serde_yaml::from_str(&format!("{{ source: {source}, {queue} }}"))?;
                node["input_types"][input] = ty.into();
            }
        }
    }
    let log = plan.out.join(format!("{slug}.log"));
    eprintln!("arm: {} ({n} selections, at most {max_s:.0} s; log {})", s.spec.name, log.display());
    let (mut child, file, mut sampler) = start_dora(plan.root, &yaml, &slug, max_s, &log)?;
    let start = Instant::now();
    let mut stopping: Option<Instant> = None;
    let status = loop {
        if let Some(st) = child.try_wait()? {
            break st;
        }
        sampler.sample();
        let (_, done) = answered(&read_records(&record).unwrap_or_default(), n);
        if stopping.is_none() && (done >= n || start.elapsed().as_secs_f64() > max_s) {
            // A second more for the arm's last states after its last report.
            std::thread::sleep(Duration::from_secs(1));
            let _ = Command::new("kill").arg("-INT").arg(child.id().to_string()).status();
            stopping = Some(Instant::now());
        }
        if stopping.is_some_and(|t| t.elapsed() > Duration::from_secs(60)) {
            let _ = child.kill();
        }
        std::thread::sleep(Duration::from_millis(500));
    };
    let _ = std::fs::remove_file(&file);
    if !status.success() && stopping.is_none() {
        return Err(crate::dora_failed(&s.spec.name, status, &log));
    }
    Ok((s, read_records(&record)?, yaml))
}

/// The goal of each of the case's first `n` selections, judged (a later
/// one may have been cut off by the end of the run).
fn goals_of(case: &str, s: &Scenario, records: &[Record], n: usize, cfg: &OpenArmConfig) -> Vec<GoalOutcome> {
    let truth = s.robot_truth(0, 0.0);
    let first: Vec<u64> = records.iter().filter_map(|r| if let Record::Selection { selection_id, .. } = r { Some(*selection_id) } else { None }).take(n).collect();
    records
        .iter()
        .filter_map(|r| match r {
            Record::Goal { selection_id, task, position, .. } if first.contains(selection_id) => Some((*selection_id, task.clone(), *position)),
            _ => None,
        })
        .map(|(selection_id, task, target_m)| {
            let goal_id = format!("selection-{selection_id}");
            let last = records.iter().rev().find_map(|r| match r {
                Record::Status { rx, goal_id: g, status, message, .. } if *g == goal_id && GoalState::parse(status).is_some_and(GoalState::is_terminal) => Some((*rx, status.clone(), message.clone())),
                _ => None,
            });
            let (final_status, message) = last.as_ref().map_or(("none".to_string(), String::new()), |l| (l.1.clone(), l.2.clone()));
            let hand_m = last.as_ref().filter(|l| l.1 == GoalState::Succeeded.as_str()).and_then(|l| {
                records.iter().find_map(|r| match r {
                    Record::Arm { rx, hand, .. } if *rx > l.0 => Some(*hand),
                    _ => None,
                })
            });
            let error_cm = hand_m.map(|h| (0..3).map(|i| (h[i] - target_m[i]).powi(2)).sum::<f64>().sqrt() * 100.0);
            // The object the goal is for: the truth object nearest its target.
            let nearest = truth.objects.iter().map(|o| (o, (0..3).map(|i| (o.position[i] - target_m[i]).powi(2)).sum::<f64>().sqrt())).min_by(|a, b| a.1.total_cmp(&b.1));
            let object = nearest.filter(|(_, d)| *d < 0.10).map(|(o, _)| o);
            let truth_out_of_reach = object.is_some_and(|o| cfg.unreachable(&eyerac::transforms::pose_from(o.position, [0.0; 3])).is_some());
            let cued = last.as_ref().is_some_and(|l| records.iter().any(|r| matches!(r, Record::Cue { rx, selection_id: id, .. } if *id == selection_id && *rx >= l.0)));
            GoalOutcome { case: case.into(), goal_id, task, target_m, object: object.map(|o| o.id.clone()), truth_out_of_reach, final_status, message, hand_m, error_cm, cued }
        })
        .collect()
}

/// Each stop-pictogram cancel of a running goal: its message's own time →
/// the first arm state after it that is not moving, ms.
fn cancel_stops_ms(records: &[Record]) -> Vec<f64> {
    records
        .iter()
        .filter_map(|r| match r {
            Record::Cancel { goal_id, reason, at, .. } if reason == "stop pictogram" && selection_of_goal(goal_id).is_some() => Some(*at),
            _ => None,
        })
        .filter_map(|sent| {
            records.iter().find_map(|r| match r {
                Record::Arm { at, moving: false, .. } if *at > sent => Some((at - sent) * 1e3),
                _ => None,
            })
        })
        .collect()
}

pub fn run(plan: &Plan) -> eyre::Result<()> {
    let root = plan.root;
    let arm_env = |k: &str, v: &str| ("arm".to_string(), k.to_string(), v.to_string());
    let slow = [arm_env("OPENARM_MAX_SPEED_M_S", "0.05"), arm_env("OPENARM_TASK_S", "30")];
    let cases: [(&str, usize, &[(String, String, String)]); 3] = [("scenarios/su1.yml", plan.selections, &[]), ("scenarios/arm-reach.yml", plan.selections, &[]), ("scenarios/stop.yml", 2, &slow)];
    let mut goals = Vec::new();
    let mut stops = Vec::new();
    let mut cancels = 0;
    let mut placement = String::new();
    for (scenario, n, extra) in cases {
        let path = root.join(scenario).canonicalize().wrap_err_with(|| scenario.to_string())?;
        let (s, records, yaml) = run_case(plan, &path, n, extra, 60.0 + 12.0 * n as f64)?;
        let (cfg, p) = arm_config(&yaml)?;
        placement = p;
        let case_goals = goals_of(&s.spec.name, &s, &records, n, &cfg);
        for g in &case_goals {
            eprintln!("  {} {} {}: {} {} {}", g.case, g.goal_id, g.task, g.final_status, g.message, g.error_cm.map_or(String::new(), |e| format!("(hand {e:.1} cm from the target)")));
        }
        goals.extend(case_goals);
        let case_stops = cancel_stops_ms(&records);
        cancels += records.iter().filter(|r| matches!(r, Record::Cancel { reason, goal_id, .. } if reason == "stop pictogram" && selection_of_goal(goal_id).is_some())).count();
        stops.extend(case_stops);
    }
    let reached = |g: &GoalOutcome| g.error_cm.is_some_and(|e| e <= 2.0);
    // The stop case's goal is cancelled on purpose: neither reached nor missed.
    let reachable: Vec<&GoalOutcome> = goals.iter().filter(|g| !g.truth_out_of_reach && g.case != "stop").collect();
    let reachable_reached = reachable.iter().filter(|g| reached(g)).count();
    let unreachable: Vec<&GoalOutcome> = goals.iter().filter(|g| g.message.contains("unreachable")).collect();
    let summary = Summary {
        goals_sent: goals.len(),
        reached_within_2cm: goals.iter().filter(|g| reached(g)).count(),
        reachable_goals: reachable.len(),
        reachable_reached_within_2cm: reachable_reached,
        reached_share: if reachable.is_empty() { f64::NAN } else { reachable_reached as f64 / reachable.len() as f64 },
        refused_unreachable: unreachable.len(),
        refused_unreachable_truly_out_of_reach: unreachable.iter().filter(|g| g.truth_out_of_reach).count(),
        refused_unreachable_cued: unreachable.iter().filter(|g| g.cued).count(),
        cancels,
        cancel_stop_ms_max: stops.iter().copied().reduce(f64::max),
        cancel_stop_ms: stops,
        packages: packages(root)?,
        base_from_arm: placement,
        goals,
        command: std::env::args().collect::<Vec<_>>().join(" "),
        commit: commit_of(root),
    };
    std::fs::write(plan.out.join("summary.json"), serde_json::to_string_pretty(&summary)? + "\n")?;
    println!(
        "arm: {} goals sent; {} of {} within the arm's reach reached within 2 cm ({:.0} %); {} refused as unreachable ({} truly out of reach, {} cued to the user); {} cancels, hand still {} ms after the cancel at most",
        summary.goals_sent,
        summary.reachable_reached_within_2cm,
        summary.reachable_goals,
        summary.reached_share * 100.0,
        summary.refused_unreachable,
        summary.refused_unreachable_truly_out_of_reach,
        summary.refused_unreachable_cued,
        summary.cancels,
        summary.cancel_stop_ms_max.map_or("(none measured)".into(), |m| format!("{m:.0}"))
    );
    Ok(())
}
