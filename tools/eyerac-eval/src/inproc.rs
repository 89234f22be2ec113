//! `eyerac-eval in-process`: the same scenarios through the library code
//! without dora (`eyerac_evaluation::in_process`), configured from the
//! same dataflow the `run` mode starts; then a sweep of the matcher's
//! inlier threshold over the selections it made (the matcher alone again
//! on each selection's own robot frame): success and sent against the
//! threshold.

use std::path::Path;

use eyerac::catalog::Catalog;
use eyerac::gaze_cursor::CursorConfig;
use eyerac::localizer::service::ServiceConfig;
use eyerac::matcher::service::{Ahead, MatcherService, match_selection};
use eyerac::robot::ArmConfig;
use eyerac::schema::{ObjectRole, Selection};
use eyerac::settings::{number, parse};
use eyerac_evaluation::in_process::{Chain, run, trained_detections};
use eyerac_evaluation::{CaseSummary, Record, first_selections, robot_object};
use eyerac_sim::capture::{FixationParams, SimConfig};
use eyerac_sim::scene::detector::SimulatedDetector;
use eyerac_sim::scene::export::DatasetKind;
use eyerac_sim::scene::scenario::{Scenario, arm_poses, repo_root_of};
use eyre::eyre;
use serde::Serialize;

use crate::random_scenes::TrainedObjects;
use crate::{case_slug, dataflow_for, render_scale_of};

/// The `env:` of node `id` (and of its operators) in `yaml`.
fn env_of(yaml: &serde_yaml::Value, id: &str) -> impl Fn(&str) -> Option<String> + use<> {
    let node = yaml["nodes"].as_sequence().into_iter().flatten().find(|n| n["id"].as_str() == Some(id)).cloned().unwrap_or_default();
    let mut pairs: Vec<(String, String)> = Vec::new();
    let mut add = |env: &serde_yaml::Value| {
        for (k, v) in env.as_mapping().cloned().unwrap_or_default() {
            let v = v.as_str().map(str::to_string).or_else(|| serde_yaml::to_string(&v).ok().map(|s| s.trim().to_string())).unwrap_or_default();
            pairs.push((k.as_str().unwrap_or_default().to_string(), v));
        }
    };
    add(&node["env"]);
    for op in node["operators"].as_sequence().into_iter().flatten() {
        add(&op["env"]);
    }
    move |k: &str| pairs.iter().find(|p| p.0 == k).map(|p| p.1.clone())
}

/// The chain as `yaml` (the evaluation's dataflow) configures its nodes.
pub(crate) fn chain_for(root: &Path, yaml: &serde_yaml::Value, s: &Scenario, fps: f64) -> eyre::Result<Chain> {
    let catalog = |get: &dyn Fn(&str) -> Option<String>| Catalog::load(&root.join(eyerac::catalog::path_from_settings(get).0)).map_err(|e| eyre!(e));
    let cursor_env = env_of(yaml, "gaze-cursor");
    let localizer_env = env_of(yaml, "localizer");
    // The dataflow's arm is the OpenArm stack; without dora there is no
    // MuJoCo to drive, so the reference arm keeps its time (its speed and
    // task time; its reach is its own, Kinova's: wider than OpenArm's).
    let robot_env = env_of(yaml, "arm");
    let d = ArmConfig::default();
    let arm = ArmConfig {
        speed_m_s: number(&robot_env, "OPENARM_MAX_SPEED_M_S", d.speed_m_s).map_err(|e| eyre!(e))?,
        task_s: number(&robot_env, "OPENARM_TASK_S", d.task_s).map_err(|e| eyre!(e))?,
        home: arm_poses(&s.spec).0,
        contract: eyerac::robot::Contract { workspace: eyerac::workspace::Workspace::from_settings(&robot_env).map_err(|e| eyre!(e))?, ..d.contract.clone() },
        ..d
    };
    Ok(Chain {
        cursor: CursorConfig::from_settings(&cursor_env).map_err(|e| eyre!(e))?,
        cursor_catalog: catalog(&cursor_env)?,
        matcher: MatcherService::from_settings(env_of(yaml, "matcher")).map_err(|e| eyre!(e))?,
        localizer: ServiceConfig::from_settings(&localizer_env).map_err(|e| eyre!(e))?,
        localizer_catalog: catalog(&localizer_env)?,
        arm,
        fps,
        robot_fps: fps,
        gaze_hz: SimConfig::default().gaze_hz,
        fixation: FixationParams::default(),
        pictograms: SimulatedDetector::new(DatasetKind::Pictograms),
        objects: SimulatedDetector::new(DatasetKind::Objects),
        object_model: None,
        world_camera_id: parse(&env_of(yaml, "pupil-source"), "PUPIL_CAMERA_ID", "world".to_string()).map_err(|e| eyre!(e))?,
    })
}

/// One point of the threshold sweep: the swept setting's value.
#[derive(Serialize)]
pub(crate) struct SweepPoint {
    pub value: f64,
    pub sent: usize,
    pub correct: usize,
    pub selections: usize,
}

/// The matcher settings the in-process sweep can vary.
pub(crate) const SWEEPABLE: [&str; 3] = ["MATCH_CARD_MAX_SURROUND", "MATCH_CARD_MIN_FACE", "MATCH_MIN_INLIERS"];

/// `cfg` with the swept setting `key` at `v`.
pub(crate) fn swept(cfg: &eyerac::matcher::MatcherConfig, key: &str, v: f64) -> eyre::Result<eyerac::matcher::MatcherConfig> {
    use eyerac::matcher::MatcherConfig;
    Ok(match key {
        "MATCH_CARD_MAX_SURROUND" => MatcherConfig { card_max_surround: v, ..cfg.clone() },
        "MATCH_CARD_MIN_FACE" => MatcherConfig { card_min_face: v, ..cfg.clone() },
        // With the surround's: the inliers a box needs either way.
        "MATCH_MIN_INLIERS" if v >= 0.0 && v.fract() == 0.0 => MatcherConfig { min_inliers: v as usize, surround_min_inliers: v as usize, ..cfg.clone() },
        other => eyre::bail!("cannot sweep {other} = {v}: one of {SWEEPABLE:?} (inliers: whole numbers)"),
    })
}

/// What `in-process` runs each scenario with.
pub(crate) struct Plan<'a> {
    pub root: &'a Path,
    /// Selections per case (None: the scenario's).
    pub selections: Option<usize>,
    pub out: &'a Path,
    pub fps: f64,
    pub robot_task_s: f64,
    /// The setting swept and its values.
    pub sweep: (&'a str, &'a [f64]),
    /// Settings given to the chain's nodes: `(node, key, value)`.
    pub extra: &'a [(String, String, String)],
    /// The robot's boxes from this trained model; None: the scene truth.
    pub trained_objects: Option<&'a TrainedObjects>,
}

/// Runs `scenario` in process; writes `<case>.in-process.{records.jsonl,json}`.
pub(crate) fn run_case(p: &Plan, scenario: &Path) -> eyre::Result<()> {
    let Plan { root, selections, out, fps, robot_task_s, sweep, extra, trained_objects } = *p;
    let mut s = Scenario::load(scenario, &repo_root_of(scenario)).map_err(|e| eyre!(e))?;
    let n = selections.unwrap_or(s.spec.selections as usize);
    let slug = case_slug(&s.spec.name);
    let yaml = dataflow_for(root, scenario, fps, robot_task_s, Path::new("/dev/null"), out, &slug, extra)?;
    s.render_scale = render_scale_of(&yaml).unwrap_or(1.0);
    let mut chain = chain_for(root, &yaml, &s, fps)?;
    chain.object_model = trained_objects.map(TrainedObjects::load).transpose()?;
    // The sweep decides again on the boxes the run had: its own model.
    let mut sweep_model = trained_objects.map(TrainedObjects::load).transpose()?;
    let matcher_cfg = chain.matcher.cfg.clone();
    let objects = chain.objects;
    let last = eyerac_evaluation::matcher::look_times(&s, n).last().copied().unwrap_or(0.0);
    eprintln!("{} in process: {n} selections asked", s.spec.name);
    let started = std::time::Instant::now();
    let mut last_report = 0usize;
    let made = run(&s, chain, n, 2.0 * last + 60.0, |made, t| {
        if made >= last_report + 10 {
            last_report = made;
            eprintln!("  {}: {made} / {n} selections at scenario time {t:.0} s ({:.0} s so far)", s.spec.name, started.elapsed().as_secs_f64());
        }
    })
    .map_err(|e| eyre!(e))?;
    let records = first_selections(&made.records, n);
    let lines: Vec<String> = records.iter().map(serde_json::to_string).collect::<Result<_, _>>()?;
    std::fs::write(out.join(format!("{slug}.in-process.records.jsonl")), lines.join("\n") + "\n")?;
    let outcomes = crate::score_case(&s, &records, fps)?;
    crate::write_outcomes(&out.join(format!("{slug}.in-process.outcomes.csv")), &outcomes)?;
    let summary = CaseSummary::of(&s.spec.name, &outcomes);
    eprintln!(
        "  {} in process: {} selections, {} sent ({:.1} %), {} correct, {} false ({:.0} s)",
        s.spec.name,
        summary.measurements,
        summary.sent,
        summary.sent_rate(),
        summary.correct,
        summary.false_sends,
        started.elapsed().as_secs_f64()
    );
    // The sweep: each selection's primary match again, on its own robot frame.
    let same_scene = s.spec.user.scene == s.spec.robot.scene;
    let mut points = Vec::new();
    // Each selection with the robot frame its primary match used.
    let sels: Vec<(&Selection, u64)> = made
        .selections
        .iter()
        .take(n)
        .filter_map(|sel| {
            records.iter().find_map(|r| match r {
                Record::Match { selection_id, role, robot_frame_index, .. } if *selection_id == sel.selection_id && role == ObjectRole::Primary.as_str() => Some((sel, *robot_frame_index)),
                _ => None,
            })
        })
        .collect();
    let (key, values) = sweep;
    for &v in values {
        let cfg = swept(&matcher_cfg, key, v)?;
        let (mut sent, mut correct) = (0, 0);
        for (sel, robot_index) in &sels {
            let t = *robot_index as f64 / fps;
            let (color, _, _) = s.robot_messages(*robot_index, t, t).map_err(|e| eyre!(e))?;
            let dets = match sweep_model.as_mut() {
                Some(m) => trained_detections(m, &color).map_err(|e| eyre!(e))?,
                None => objects.detect(&s.robot_truth(*robot_index, t), color.frame.clone()),
            };
            let r = match_selection(&cfg, &Ahead::default(), sel, &color, &dets, &color.frame);
            let Some(Ok((b, _))) = r.iter().find(|m| m.role == ObjectRole::Primary).map(|m| m.object.clone()) else { continue };
            sent += 1;
            let on = robot_object(&s, *robot_index, fps, [b.x, b.y, b.width, b.height]);
            let meant = outcomes.iter().find(|o| o.selection_id == sel.selection_id).and_then(|o| o.intended.clone().filter(|i| Some(i) == o.selected.as_ref()));
            if same_scene && meant.as_deref() == Some(on.as_str()) {
                correct += 1;
            }
        }
        points.push(SweepPoint { value: v, sent, correct, selections: sels.len() });
    }
    let saved = serde_json::json!({
        "summary": summary,
        "asked": n,
        "fps": fps,
        "detector": trained_objects.map_or_else(|| "scene truth".to_string(), |t| t.describe(root)),
        "swept": key,
        "sweep": points,
        "seconds": started.elapsed().as_secs_f64().round(),
        "command": std::env::args().collect::<Vec<_>>().join(" "),
        "commit": crate::commit_of(root),
    });
    std::fs::write(out.join(format!("{slug}.in-process.json")), serde_json::to_string_pretty(&saved)?)?;
    Ok(())
}
