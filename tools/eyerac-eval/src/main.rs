//! `eyerac-eval`: the SU cases (the paper's Table 4) through the real
//! dataflow. `run` starts the embedded default on each scenario with
//! `dora run` — simulated Pupil Capture over ZMQ → Pupil source → gaze
//! cursor → matcher → localizer → the OpenArm arm, detectors simulated
//! from the scene truth (no object model yet) — adds a recorder
//! node on the decision edges, samples every node's CPU and memory, then
//! scores each selection against the scenario's truth. `report` writes
//! the report folder (markdown, CSV, PNG) from the saved cases.

mod arm;
mod card_finder;
mod faults;
mod fuzz;
mod inproc;
mod latency;
mod natural_viewing;
mod plot;
mod procs;
mod random_scenes;
mod soak;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use clap::{Args, Parser, Subcommand};
use eyerac_evaluation::matcher::look_times;
use eyerac_evaluation::{CaseSummary, Clocks, Outcome, PAPER_TABLE4, Record, answered, first_selections, score};
use eyerac_sim::scene::scenario::{Scenario, repo_root_of};
use eyre::{Context, bail, eyre};
use serde::{Deserialize, Serialize};

#[derive(Parser)]
#[command(version, about = "SU-case evaluation through the real dataflow, with a report")]
struct Cli {
    #[command(subcommand)]
    cmd: Cmd,
}

/// Where the chain's boxes come from in a run through dora.
#[derive(clap::ValueEnum, Clone, Copy, PartialEq, Debug)]
pub(crate) enum Detectors {
    Truth,
    Trained,
}

/// What `run` and `in-process` both take.
#[derive(clap::Args)]
struct Cases {
    /// Scenario files (default: the four SU cases).
    scenarios: Vec<PathBuf>,
    /// Selections per case (default: the scenario's `selections`).
    #[arg(long)]
    selections: Option<usize>,
    /// Report folder.
    #[arg(long, default_value = "reports/su")]
    out: PathBuf,
    /// World and robot frame rate of the simulated cameras.
    #[arg(long, default_value_t = 10.0)]
    fps: f64,
    /// The arm's time per task (`OPENARM_TASK_S`): short, so that it is free for the next look.
    #[arg(long, default_value_t = 0.1)]
    robot_task_s: f64,
    /// `NODE:KEY=VALUE`: a setting for a node's `env:` (e.g.
    /// `matcher:MATCH_ICON_MIN_CORRELATION=0`), for comparing settings.
    #[arg(long = "env")]
    envs: Vec<String>,
}

/// Where the in-process chain's robot boxes come from.
#[derive(Args)]
struct ObjectBoxes {
    /// The robot's boxes from the trained object model as dataflow.yml
    /// runs it (its yolo-objects' model and threshold), on every robot
    /// frame, instead of the scene truth (the pictograms stay truth).
    #[arg(long)]
    trained_objects: bool,
}

impl ObjectBoxes {
    fn trained(&self, root: &Path) -> eyre::Result<Option<random_scenes::TrainedObjects>> {
        self.trained_objects.then(|| random_scenes::TrainedObjects::of_dataflow(root)).transpose()
    }
}

/// How the generated tables of `random-scenes` and `card-finder` are seen.
#[derive(Args)]
struct Tables {
    #[arg(long, default_value = "config/seeds.yml")]
    registry: PathBuf,
    /// The robot's RGB-D camera mode (scene::rig): d455-640x480, or
    /// d455-1280x720 (colour 1280×720, depth 848×480, aligned by the
    /// camera model): more pixels on each card.
    #[arg(long, default_value = "d455-640x480")]
    robot_camera: String,
    /// The user's head frames rendered at this share of their pixels
    /// and scaled up, as the simulated Capture's `--render-scale`
    /// (default: the embedded dataflow's); 1: full detail, as a real
    /// Pupil Core world camera sees.
    #[arg(long)]
    user_render_scale: Option<f64>,
}

#[derive(Subcommand)]
enum Cmd {
    /// Run each scenario through `dora run` and score it; then write the report.
    Run {
        #[command(flatten)]
        cases: Cases,
        /// The boxes the chain sees: `truth` (the simulators' scene-truth
        /// detectors) or `trained` (the YOLO operators with the shipped
        /// models at their thresholds, as dataflow.yml declares them).
        #[arg(long, value_enum, default_value_t = Detectors::Truth)]
        detectors: Detectors,
    },
    /// The same scenarios through the library code without dora (decisions
    /// only, no latency), and a sweep of one matcher threshold over the
    /// selections made; then the report (with both modes).
    InProcess {
        #[command(flatten)]
        cases: Cases,
        /// The setting swept: MATCH_CARD_MAX_SURROUND (the card found by its
        /// frame: how alike its surround must be), MATCH_CARD_MIN_FACE or
        /// MATCH_MIN_INLIERS (with the surround's).
        #[arg(long, default_value = "MATCH_CARD_MAX_SURROUND")]
        sweep_key: String,
        /// Its values.
        #[arg(long, value_delimiter = ',', default_value = "0.2,0.25,0.3,0.35,0.4,0.5,0.6")]
        sweep: Vec<f64>,
        #[command(flatten)]
        boxes: ObjectBoxes,
    },
    /// Run one scenario for a long time at camera rate and report memory
    /// per node and every stream's rate and age on arrival over time.
    Soak {
        /// Scenario (default: SU1).
        #[arg(long, default_value = "scenarios/su1.yml")]
        scenario: PathBuf,
        /// How long, minutes.
        #[arg(long, default_value_t = 60.0)]
        minutes: f64,
        /// World and robot frame rate asked of the simulated cameras.
        #[arg(long, default_value_t = 30.0)]
        fps: f64,
        /// Seconds between memory samples in the report.
        #[arg(long, default_value_t = 10.0)]
        every: f64,
        /// Fail on memory growth above this per process, MB/h…
        #[arg(long, default_value_t = 10.0)]
        max_growth_mb_h: f64,
        /// …after this long (start-up allocations are not a leak).
        #[arg(long, default_value_t = 300.0)]
        settle_s: f64,
        /// Fail when less than this share of a stream's messages arrives.
        #[arg(long, default_value_t = 0.9)]
        min_delivered: f64,
        #[arg(long, default_value = "reports/soak")]
        out: PathBuf,
    },
    /// Decision → goal at camera rate with the trained detectors in the
    /// loop, the simulators out of the measurement (both pre-render, then
    /// serve from memory): each stage's p50/p95/p99, the robot frame's age,
    /// CPU cores and peak memory per node, into OUT/summary.json,
    /// OUT/report.md and OUT/latency.png.
    Latency {
        /// Scenario files (default: SU1, SU2 and same-pictogram; SU3 sends nothing by design).
        scenarios: Vec<PathBuf>,
        /// Selections per case.
        #[arg(long, default_value_t = 80)]
        selections: usize,
        /// World and robot frame rate.
        #[arg(long, default_value_t = 30.0)]
        fps: f64,
        /// Passes of each gaze script the Capture simulator casts ahead and loops.
        #[arg(long, default_value_t = 2)]
        passes: u32,
        /// Robot frames developed ahead and sent in turn.
        #[arg(long, default_value_t = 30)]
        robot_frames: u64,
        #[arg(long, value_enum, default_value_t = Detectors::Trained)]
        detectors: Detectors,
        /// The arm's time per task: short, so that it is free for the next look.
        #[arg(long, default_value_t = 0.1)]
        robot_task_s: f64,
        /// `NODE:KEY=VALUE`: a setting for a node's `env:`.
        #[arg(long = "env")]
        envs: Vec<String>,
        #[arg(long, default_value = "reports/latency")]
        out: PathBuf,
        /// Run nothing: the summary, report and plot again from the cases
        /// saved in OUT (after a change to what they report).
        #[arg(long)]
        from_saved: bool,
    },
    /// Mutated messages through a running dataflow to every typed input of
    /// the gaze cursor, matcher, localizer and both arms: no node may fail
    /// or panic, each counts its drops (tests/dataflows/fuzz.yml).
    Fuzz {
        /// Messages on each of the peer's outputs (every tenth valid).
        #[arg(long, default_value_t = 300)]
        messages: usize,
        #[arg(long, default_value = "reports/fuzz")]
        out: PathBuf,
    },
    /// The fault matrix: each node SIGKILLed in turn while the arm runs a
    /// task (scenarios/stop.yml); whether the arm halted in time and no
    /// wrong goal was sent, into OUT/summary.json and OUT/report.md. Fails
    /// when a fault did not hold.
    Faults {
        #[arg(long, default_value = "scenarios/stop.yml")]
        scenario: PathBuf,
        /// Nodes to kill, in turn (default: every node but the recorder).
        #[arg(long, value_delimiter = ',')]
        nodes: Vec<String>,
        /// The arm's time per task: long, so the fault comes while it runs.
        #[arg(long, default_value_t = 30.0)]
        robot_task_s: f64,
        #[arg(long, default_value = "reports/faults")]
        out: PathBuf,
    },
    /// The matcher's card finder alone on the generated tables of
    /// `random-scenes`: the share of the cards a camera sees whole that it
    /// finds by their frame — around its object's box and in the robot's
    /// whole image, and around the pictogram's box in the user's view — by
    /// card size, slant and light, into OUT/summary.json and OUT/cards.csv.
    CardFinder {
        #[arg(long, default_value = "random-scenes-tune")]
        seeds: String,
        #[arg(long, default_value_t = 30)]
        scenes: u64,
        #[command(flatten)]
        tables: Tables,
        #[arg(long, default_value = "out/card-finder")]
        out: PathBuf,
    },
    /// The matcher on generated tables nobody tuned it on (in process,
    /// scene-truth detectors, or `--trained-objects`): per scene selections, sent, correct, false;
    /// the distribution over scenes and the worst scenes' reasons, into
    /// OUT/summary.json and OUT/scenes.csv (each case's files in OUT/cases).
    RandomScenes {
        /// Seed range of config/seeds.yml: random-scenes-tune to tune on,
        /// random-scenes-report for the figures (nothing is fitted there).
        #[arg(long, default_value = "random-scenes-report")]
        seeds: String,
        #[arg(long, default_value_t = 30)]
        scenes: u64,
        /// Extra cases where the robot sees another table: every send false.
        #[arg(long, default_value_t = 3)]
        other_tables: u64,
        /// Selections per scene.
        #[arg(long, default_value_t = 20)]
        selections: u32,
        #[arg(long, default_value_t = 10.0)]
        fps: f64,
        #[command(flatten)]
        tables: Tables,
        /// `NODE:KEY=VALUE`: a setting for a node's `env:` (e.g.
        /// `matcher:MATCH_MIN_INLIERS=6`), for comparing settings.
        #[arg(long = "env")]
        envs: Vec<String>,
        #[command(flatten)]
        boxes: ObjectBoxes,
        #[arg(long, default_value = "reports/random-scenes")]
        out: PathBuf,
    },
    /// Looking is not commanding (the "Midas touch"): generated tables
    /// viewed by a person who just looks around and now and then selects on
    /// purpose (in process, scene-truth detectors); what just looking
    /// selected and sent per 10 minutes, and how the intended selections
    /// fared, into OUT/summary.json, OUT/scenes.csv and OUT/unintended.csv.
    NaturalViewing {
        /// Seed range of config/seeds.yml: natural-viewing-tune to tune on,
        /// natural-viewing-report for the figures (nothing is fitted there).
        #[arg(long, default_value = "natural-viewing-report")]
        seeds: String,
        #[arg(long, default_value_t = 6)]
        scenes: u64,
        /// Minutes of viewing per table.
        #[arg(long, default_value_t = 10.0)]
        minutes: f64,
        /// An intended selection about this often, s.
        #[arg(long, default_value_t = 34.0)]
        intended_every_s: f64,
        #[arg(long, default_value_t = 10.0)]
        fps: f64,
        #[arg(long, default_value = "config/seeds.yml")]
        registry: PathBuf,
        /// `NODE:KEY=VALUE`: a setting for a node's `env:` (e.g.
        /// `gaze-cursor:GAZE_SELECTION_RULE=dwell`), for comparing rules.
        #[arg(long = "env")]
        envs: Vec<String>,
        #[arg(long, default_value = "reports/midas")]
        out: PathBuf,
    },
    /// The arm through the whole chain (the embedded default's OpenArm
    /// stack): SU1's goals reached within 2 cm, an out-of-reach card
    /// refused and cued, the stop card's cancel timed to a still hand;
    /// into OUT/summary.json.
    Arm {
        /// Selections per case (SU1, arm-reach).
        #[arg(long, default_value_t = 6)]
        selections: usize,
        #[arg(long, default_value = "reports/arm")]
        out: PathBuf,
    },
    /// Write the report folder from the cases saved there.
    Report {
        #[arg(long, default_value = "reports/su")]
        out: PathBuf,
        /// Score the saved records again first (after a change to the
        /// scoring): each case's scenario is found in scenarios/ by name.
        #[arg(long)]
        rescore: bool,
    },
}

/// What one case run leaves in the report folder (`<case>.json`).
#[derive(Serialize, Deserialize)]
pub(crate) struct SavedCase {
    summary: serde_json::Value,
    /// Selections asked for (the run stops once they are answered).
    asked: usize,
    seconds: f64,
    fps: f64,
    nodes: Vec<procs::NodeUsage>,
    /// dwell complete → goal of every sent selection, ms (for the plot).
    total_ms: Vec<f64>,
    command: String,
    /// The commit the binaries were built from (`-dirty`: with changes).
    #[serde(default)]
    commit: String,
    /// Where the chain's boxes came from (runs before this field: scene truth).
    #[serde(default = "scene_truth")]
    detector: String,
    /// The user's frames pre-rendered and replayed every this many passes
    /// of the gaze script (`SIM_PRERENDER_PASSES`); None: cast live.
    #[serde(default)]
    replay_passes: Option<u32>,
}

fn scene_truth() -> String {
    "scene truth (the simulators' detectors)".into()
}

/// `git describe` of the working tree, for the report.
pub(crate) fn commit_of(root: &Path) -> String {
    let git = |args: &[&str]| Command::new("git").current_dir(root).args(args).output().ok().map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string()).unwrap_or_default();
    let dirty = !git(&["status", "--porcelain", "--untracked-files=no"]).is_empty();
    format!("{}{}", git(&["rev-parse", "--short", "HEAD"]), if dirty { "-dirty" } else { "" })
}

pub(crate) fn case_slug(name: &str) -> String {
    name.to_lowercase().replace('.', "-")
}

/// The embedded default for `scenario`: same nodes and edges, without its
/// `build:` steps (built before) and the live view (a viewer, not part of
/// the chain), with the scenario's catalog, a recorder on the decision
/// edges and an arm that is quick to finish.
/// Settings for nodes' `env:`: (node, key, value) from `NODE:KEY=VALUE`.
pub(crate) fn parse_envs(envs: &[String]) -> eyre::Result<Vec<(String, String, String)>> {
    envs.iter()
        .map(|e| {
            let (node, kv) = e.split_once(':').ok_or_else(|| eyre!("--env {e}: expected NODE:KEY=VALUE"))?;
            let (k, v) = kv.split_once('=').ok_or_else(|| eyre!("--env {e}: expected NODE:KEY=VALUE"))?;
            Ok((node.to_string(), k.to_string(), v.to_string()))
        })
        .collect()
}

pub(crate) fn dataflow_for(root: &Path, scenario: &Path, fps: f64, robot_task_s: f64, record: &Path, out: &Path, slug: &str, extra: &[(String, String, String)]) -> eyre::Result<serde_yaml::Value> {
    let text = std::fs::read_to_string(root.join("dataflow.embedded.yml"))?;
    let mut yaml: serde_yaml::Value = serde_yaml::from_str(&text)?;
    let rel = scenario.strip_prefix(root).unwrap_or(scenario).to_string_lossy().to_string();
    // The scenario's own catalog (SU2 breaks the class mapping there) for
    // the gaze cursor and the localizer.
    let spec = eyerac_sim::scene::spec::ScenarioSpec::load(scenario).map_err(|e| eyre!(e))?;
    let catalog = spec.resolve(&spec.catalog).to_string_lossy().to_string();
    let nodes = yaml["nodes"].as_sequence_mut().ok_or_else(|| eyre!("dataflow.embedded.yml: no nodes"))?;
    nodes.retain(|n| n["id"].as_str() != Some("live-view"));
    for node in nodes.iter_mut() {
        let m = node.as_mapping_mut().ok_or_else(|| eyre!("node is not a mapping"))?;
        m.remove("build");
        for op in m.get_mut("operators").and_then(|o| o.as_sequence_mut()).into_iter().flatten() {
            if let Some(op) = op.as_mapping_mut() {
                op.remove("build");
            }
        }
        if let Some(args) = m.get_mut("args").and_then(|a| a.as_str().map(str::to_string)) {
            let args = args.replace("scenarios/su1.yml", &rel).replace("--fps 10", &format!("--fps {fps}"));
            m.insert("args".into(), args.into());
        }
        let id = m.get("id").and_then(|i| i.as_str()).unwrap_or_default().to_string();
        let env = m.entry("env".into()).or_insert_with(|| serde_yaml::Mapping::new().into());
        let env = env.as_mapping_mut().ok_or_else(|| eyre!("{id}: env is not a mapping"))?;
        match id.as_str() {
            "gaze-cursor" => {
                env.insert(eyerac::catalog::SETTING.into(), catalog.clone().into());
            }
            "localizer" => {
                env.insert(eyerac::catalog::SETTING.into(), catalog.clone().into());
            }
            "arm" => {
                env.insert("OPENARM_TASK_S".into(), robot_task_s.to_string().into());
                // As fast as the IK goes: the next look comes sooner.
                env.insert("OPENARM_MAX_SPEED_M_S".into(), "1.0".into());
            }
            "feedback" => {
                env.insert("FEEDBACK_AUDIO".into(), "wav".into());
                // Heard by nobody here, and megabytes: not kept in the report.
                let wav = std::env::temp_dir().join(format!("eyerac-eval-{slug}.wav"));
                env.insert("FEEDBACK_WAV".into(), wav.to_string_lossy().to_string().into());
            }
            "monitor" => {
                env.insert("MONITOR_REPORT".into(), out.join(format!("{slug}.monitor.json")).to_string_lossy().to_string().into());
            }
            _ => {}
        }
        for (_, k, v) in extra.iter().filter(|e| e.0 == id) {
            env.insert(k.clone().into(), v.clone().into());
        }
    }
    if let Some((node, ..)) = extra.iter().find(|e| !nodes.iter().any(|n| n["id"].as_str() == Some(e.0.as_str()))) {
        bail!("--env: no node {node:?} in the dataflow");
    }
    let recorder = format!(
        r#"
id: eval-recorder
path: target/release/eyerac-eval-recorder
env: {{ EVAL_RECORD: "{}" }}
inputs:
  selection: {{ source: gaze-cursor/gaze-cursor/selection, queue_policy: backpressure }}
  match_result: {{ source: matcher/matcher/match_result, queue_policy: backpressure }}
  goal: {{ source: localizer/goal, queue_policy: backpressure }}
  goal_status: {{ source: localizer/goal_status, queue_policy: backpressure }}
input_types:
  selection: eyerac/v1/Selection
  match_result: eyerac/v1/MatchResult
  goal: eyerac/v1/TaskGoal
  goal_status: eyerac/v1/GoalStatus
"#,
        record.display()
    );
    nodes.push(serde_yaml::from_str(&recorder)?);
    // Each run its own Capture port: the last run's simulator may still
    // hold the default's 50120 for a moment, and this one would not start.
    eyerac_sim::capture::use_free_capture_port(&mut yaml).map_err(|e| eyre!("dataflow.embedded.yml: {e}"))?;
    Ok(yaml)
}

/// The node `id` as dataflow.yml (the system on real hardware) declares it.
pub(crate) fn shipped_node(root: &Path, id: &str) -> eyre::Result<serde_yaml::Value> {
    let real: serde_yaml::Value = serde_yaml::from_str(&std::fs::read_to_string(root.join("dataflow.yml"))?)?;
    real["nodes"].as_sequence().into_iter().flatten().find(|n| n["id"].as_str() == Some(id)).cloned().ok_or_else(|| eyre!("dataflow.yml has no {id}"))
}

/// The embedded dataflow `yaml` with the trained detectors in place of the
/// simulators' scene truth: the two YOLO operators as dataflow.yml declares
/// them (models, thresholds, region of interest: one place for those), on
/// the simulated cameras' frames, every consumer of the simulated boxes fed
/// theirs. What they run, for the report.
pub(crate) fn with_trained_detectors(root: &Path, yaml: &mut serde_yaml::Value) -> eyre::Result<String> {
    const SOURCES: [(&str, &str); 2] = [("pupil-capture-sim/pictograms", "yolo-pictograms/yolo/detections"), ("robot-camera-sim/detections", "yolo-objects/yolo/detections")];
    let (mut pictograms, mut objects) = (shipped_node(root, "yolo-pictograms")?, shipped_node(root, "yolo-objects")?);
    for node in [&mut pictograms, &mut objects] {
        for op in node["operators"].as_sequence_mut().into_iter().flatten() {
            if let Some(op) = op.as_mapping_mut() {
                op.remove("build");
            }
        }
    }
    // The robot's colour frames come from its simulated camera here.
    let image = objects.get_mut("operators").and_then(|o| o.get_mut(0)).and_then(|o| o.get_mut("inputs")).and_then(|i| i.get_mut("image")).and_then(|i| i.get_mut("source"));
    match image {
        Some(source) if source.as_str() == Some("realsense/color") => *source = "robot-camera-sim/color".into(),
        other => bail!("dataflow.yml: yolo-objects' image is not from realsense/color ({other:?})"),
    }
    let describe = |n: &serde_yaml::Value| format!("{} at confidence {}", n["env"]["YOLO_MODEL"].as_str().unwrap_or("?"), n["env"]["YOLO_CONFIDENCE"].as_str().unwrap_or("its default"));
    let what = format!("trained: {}, {}", describe(&pictograms), describe(&objects));
    let nodes = yaml["nodes"].as_sequence_mut().ok_or_else(|| eyre!("the dataflow has no nodes"))?;
    let mut rewired = 0;
    for node in nodes.iter_mut() {
        if let Some(args) = node["args"].as_str() {
            let kept: Vec<&str> = args.split_whitespace().filter(|a| !matches!(*a, "--pictogram-detector" | "--object-detector")).collect();
            node["args"] = kept.join(" ").into();
        }
        for op in node.get_mut("operators").and_then(|o| o.as_sequence_mut()).into_iter().flatten() {
            if let Some(ins) = op.get_mut("inputs") {
                rewired += rewire(ins, &SOURCES);
            }
        }
        if let Some(ins) = node.get_mut("inputs") {
            rewired += rewire(ins, &SOURCES);
        }
    }
    if rewired == 0 {
        bail!("no input took the simulated detectors' boxes");
    }
    nodes.push(pictograms);
    nodes.push(objects);
    Ok(what)
}

/// Each input of `inputs` (`name: source` or `name: {source: …}`) from a
/// source of `map` fed from its replacement instead; how many.
fn rewire(inputs: &mut serde_yaml::Value, map: &[(&str, &str)]) -> usize {
    let mut n = 0;
    for (_, spec) in inputs.as_mapping_mut().into_iter().flatten() {
        let source = if spec.is_string() {
            spec
        } else {
            match spec.get_mut("source") {
                Some(s) => s,
                None => continue,
            }
        };
        if let Some((_, to)) = map.iter().find(|(from, _)| source.as_str() == Some(*from)) {
            *source = (*to).into();
            n += 1;
        }
    }
    n
}

/// `records` scored against `s`'s truth, its user frames rendered as the
/// Capture simulator rendered them; both cameras at `fps`.
pub(crate) fn score_case(s: &Scenario, records: &[Record], fps: f64) -> eyre::Result<Vec<Outcome>> {
    score(s, records, Clocks { user_fps: fps, robot_fps: fps }, |i, t| s.render_user(i, t).map(|(_, truth)| truth).map_err(Into::into)).map_err(|e| eyre!(e))
}

pub(crate) fn render_scale_of(yaml: &serde_yaml::Value) -> Option<f64> {
    let node = yaml["nodes"].as_sequence()?.iter().find(|n| n["id"].as_str() == Some("pupil-capture-sim"))?;
    let args: Vec<&str> = node["args"].as_str()?.split_whitespace().collect();
    args.iter().position(|a| *a == "--render-scale").and_then(|i| args.get(i + 1)?.parse().ok())
}

pub(crate) fn read_records(path: &Path) -> eyre::Result<Vec<Record>> {
    let text = std::fs::read_to_string(path).wrap_err_with(|| format!("{}", path.display()))?;
    text.lines().filter(|l| !l.trim().is_empty()).map(|l| serde_json::from_str(l).wrap_err_with(|| format!("{}: {l}", path.display()))).collect()
}

/// The error for a `dora run` that failed: its status and the last lines
/// of its log (a CI run keeps no log file; the lines naming a failed node
/// say why).
pub(crate) fn dora_failed(what: &str, status: std::process::ExitStatus, log: &Path) -> eyre::Report {
    const LINES: usize = 40;
    let text = std::fs::read_to_string(log).unwrap_or_default();
    let lines: Vec<&str> = text.lines().collect();
    let failed: Vec<&str> = lines.iter().filter(|l| l.contains("failed") || l.contains("panicked") || l.contains("ERROR")).take(10).copied().collect();
    let tail = &lines[lines.len().saturating_sub(LINES)..];
    eyre!("{what}: dora run failed ({status}); see {}\n{}\nits lines that name a failure:\n{}\nits last {} lines:\n{}", log.display(), start_of(&text), failed.join("\n"), tail.len(), tail.join("\n"))
}

/// Whether a `dora run` log shows its dataflow started, and if not, the
/// nodes the daemon spawned that never said they were ready (dora starts
/// the dataflow only once every node is).
fn start_of(log: &str) -> String {
    if log.contains("all nodes are ready, starting dataflow") {
        return "the dataflow started".into();
    }
    let spawned: Vec<&str> = log.lines().filter_map(|l| l.split_once(": daemon::spawner spawning node")).filter_map(|(head, _)| head.split_whitespace().last()).collect();
    let waiting: Vec<&str> = spawned.into_iter().filter(|id| !log.contains(&format!("{id}: daemon node is ready"))).collect();
    format!("the dataflow never started; nodes spawned that never said they were ready: {waiting:?}")
}

/// Writes `yaml` next to the embedded default and starts it with `dora run`
/// for at most `seconds`, its output to `log`: the child, the file (to
/// remove when done) and a sampler of its nodes' processes.
pub(crate) fn start_dora(root: &Path, yaml: &serde_yaml::Value, slug: &str, seconds: f64, log: &Path) -> eyre::Result<(std::process::Child, PathBuf, procs::Sampler)> {
    let file = root.join(format!(".eval-{}-{slug}.yml", std::process::id()));
    std::fs::write(&file, serde_yaml::to_string(yaml)?)?;
    let out = std::fs::File::create(log)?;
    let child = Command::new("dora")
        .current_dir(root)
        .arg("run")
        .arg(&file)
        .arg("--stop-after")
        .arg(format!("{seconds:.0}s"))
        .stdout(Stdio::from(out.try_clone()?))
        .stderr(Stdio::from(out))
        .spawn()
        .wrap_err("`dora` on PATH (scripts/setup puts it there)")?;
    let node_paths = yaml["nodes"].as_sequence().into_iter().flatten().filter_map(|n| Some((n["id"].as_str()?.to_string(), n["path"].as_str().unwrap_or_default().to_string()))).collect();
    let sampler = procs::Sampler::new(child.id(), node_paths);
    Ok((child, file, sampler))
}

/// Seconds a run's start may take where the Capture simulator casts its
/// frames ahead (a few hundred frames on two cores).
const PRERENDER_ALLOWANCE_S: f64 = 120.0;

/// The passes of the gaze script the Capture simulator pre-renders in `yaml`
/// (its `SIM_PRERENDER_PASSES`), None where it casts live.
pub(crate) fn prerender_passes_of(yaml: &serde_yaml::Value) -> eyre::Result<Option<u32>> {
    let node = yaml["nodes"].as_sequence().into_iter().flatten().find(|n| n["id"].as_str() == Some("pupil-capture-sim"));
    let Some(v) = node.map(|n| &n["env"]["SIM_PRERENDER_PASSES"]).filter(|v| !v.is_null()) else { return Ok(None) };
    let text = v.as_str().map(str::to_string).or_else(|| v.as_u64().map(|n| n.to_string())).unwrap_or_default();
    let passes: u32 = text.parse().map_err(|_| eyre!("pupil-capture-sim: SIM_PRERENDER_PASSES {v:?} is not a whole number"))?;
    Ok((passes > 0).then_some(passes))
}

/// One case run through dora: its scored selections, its records and what was saved.
pub(crate) struct RunCase {
    pub outcomes: Vec<Outcome>,
    pub records: Vec<Record>,
    pub saved: SavedCase,
}

/// How a case's `dora run` ended: by itself or stopped once its selections
/// were answered (its status and seconds), or stalled (stopped here).
enum Watched {
    Exited { status: std::process::ExitStatus, seconds: f64, sampler: procs::Sampler },
    Stalled,
}

/// Watches a case's `dora run` until it ends: stops it as Ctrl-C would once
/// the first `n` selections are answered (or 30 s after the `n`-th), kills
/// it 60 s after that, prints progress every 15 s; stops it as stalled
/// where no selection came within `stall_after`.
fn watch_case(name: &str, mut child: std::process::Child, mut sampler: procs::Sampler, record: &Path, n: usize, stall_after: Duration) -> eyre::Result<Watched> {
    let start = Instant::now();
    let mut last_progress = Instant::now();
    let mut stopping: Option<Instant> = None;
    let mut n_th_at: Option<Instant> = None;
    let status = loop {
        if let Some(st) = child.try_wait()? {
            break st;
        }
        sampler.sample();
        let recs = read_records(record).unwrap_or_default();
        let (made, done) = answered(&recs, n);
        if made == 0 && stopping.is_none() && start.elapsed() > stall_after {
            let _ = Command::new("kill").arg("-INT").arg(child.id().to_string()).status();
            let asked = Instant::now();
            while child.try_wait()?.is_none() && asked.elapsed() < Duration::from_secs(20) {
                std::thread::sleep(Duration::from_millis(200));
            }
            let _ = child.kill();
            let _ = child.wait();
            return Ok(Watched::Stalled);
        }
        if made >= 1 {
            sampler.mark_start();
        }
        if made >= n {
            n_th_at.get_or_insert_with(Instant::now);
        }
        // All answered, or the last one given 30 s: stop as Ctrl-C would.
        if stopping.is_none() && (done >= n || n_th_at.is_some_and(|t| t.elapsed() > Duration::from_secs(30))) {
            eprintln!("  {name}: {made} selections, the first {n}: {done} answered — stopping");
            sampler.mark_end();
            let _ = Command::new("kill").arg("-INT").arg(child.id().to_string()).status();
            stopping = Some(Instant::now());
        }
        if stopping.is_some_and(|t| t.elapsed() > Duration::from_secs(60)) {
            let _ = child.kill();
        }
        if last_progress.elapsed() >= Duration::from_secs(15) {
            last_progress = Instant::now();
            let goals = recs.iter().filter(|r| matches!(r, Record::Goal { .. })).count();
            eprintln!("  {name}: {:>4.0} s, {made} / {n} selections, {done} answered, {goals} goals", start.elapsed().as_secs_f64());
        }
        std::thread::sleep(Duration::from_millis(500));
    };
    Ok(Watched::Exited { status, seconds: start.elapsed().as_secs_f64().round(), sampler })
}

#[allow(clippy::too_many_arguments)]
fn run_case(root: &Path, scenario: &Path, selections: Option<usize>, out: &Path, fps: f64, robot_task_s: f64, extra: &[(String, String, String)], detectors: Detectors) -> eyre::Result<RunCase> {
    let mut s = Scenario::load(scenario, &repo_root_of(scenario)).map_err(|e| eyre!(e))?;
    let n = selections.unwrap_or(s.spec.selections as usize);
    let slug = case_slug(&s.spec.name);
    let looks = look_times(&s, n);
    let last_look = looks.last().copied().ok_or_else(|| eyre!("{}: no pictogram looks in its gaze script", scenario.display()))?;
    // The run is stopped once the first `n` selections are answered; this
    // bounds it should they never be (looks that select nothing: twice the
    // script's time for `n` looks).
    let seconds = (2.0 * last_look + 60.0).ceil();
    let record = out.join(format!("{slug}.records.jsonl"));
    let _ = std::fs::remove_file(&record);
    let mut yaml = dataflow_for(root, scenario, fps, robot_task_s, &record, out, &slug, extra)?;
    let detector = match detectors {
        Detectors::Truth => "scene truth (the simulators' detectors)".to_string(),
        Detectors::Trained => with_trained_detectors(root, &mut yaml)?,
    };
    // The user's frames as the Capture simulator renders them (its --render-scale).
    s.render_scale = render_scale_of(&yaml).unwrap_or(1.0);
    let replay_passes = prerender_passes_of(&yaml)?;
    if let Some(p) = replay_passes {
        s.replay_every(p, fps).map_err(|e| eyre!(e))?;
    }
    // Casting the frames ahead delays the dataflow's start.
    let prerender_s = if replay_passes.is_some() { PRERENDER_ALLOWANCE_S } else { 0.0 };
    let seconds = seconds + prerender_s;
    let log_path = out.join(format!("{slug}.log"));
    eprintln!("{}: {n} selections asked, through dora (at most {seconds:.0} s; log: {})", s.spec.name, log_path.display());
    // A run that makes no selection at all a minute past the first look
    // stalled (seen once on CI: a dataflow that never made one in 90 s; the
    // log says whether it started): it is started again, once, its
    // diagnosis printed.
    let stall_after = Duration::from_secs_f64(looks[0] + 60.0 + prerender_s);
    let mut tries = 0;
    let (status, seconds, sampler) = loop {
        tries += 1;
        let _ = std::fs::remove_file(&record);
        let (child, file, sampler) = start_dora(root, &yaml, &slug, seconds, &log_path)?;
        let watched = watch_case(&s.spec.name, child, sampler, &record, n, stall_after);
        let _ = std::fs::remove_file(&file);
        match watched? {
            Watched::Exited { status, seconds, sampler } => break (status, seconds, sampler),
            Watched::Stalled if tries < 2 => {
                let text = std::fs::read_to_string(&log_path).unwrap_or_default();
                let tail: Vec<&str> = text.lines().rev().take(20).collect::<Vec<_>>().into_iter().rev().collect();
                eprintln!(
                    "  {}: no selection {:.0} s in ({}); its log's last lines:\n{}\n  {}: starting it again",
                    s.spec.name,
                    stall_after.as_secs_f64(),
                    start_of(&text),
                    tail.join("\n"),
                    s.spec.name
                );
            }
            Watched::Stalled => {
                bail!("{}: no selection {:.0} s in, twice; {}; see {}", s.spec.name, stall_after.as_secs_f64(), start_of(&std::fs::read_to_string(&log_path).unwrap_or_default()), log_path.display())
            }
        }
    };
    if !status.success() {
        return Err(dora_failed(&s.spec.name, status, &log_path));
    }
    let records = first_selections(&read_records(&record)?, n);
    let outcomes = score_case(&s, &records, fps)?;
    write_outcomes(&out.join(format!("{slug}.outcomes.csv")), &outcomes)?;
    let summary = CaseSummary::of(&s.spec.name, &outcomes);
    let saved = SavedCase {
        summary: serde_json::to_value(&summary)?,
        asked: n,
        seconds,
        fps,
        nodes: sampler.usage(),
        total_ms: outcomes.iter().filter_map(|o| o.total_ms).collect(),
        command: std::env::args().collect::<Vec<_>>().join(" "),
        commit: commit_of(root),
        detector,
        replay_passes,
    };
    std::fs::write(out.join(format!("{slug}.json")), serde_json::to_string_pretty(&saved)?)?;
    eprintln!(
        "  {}: {} selections, {} sent ({:.1} %), {} correct, {} false; dwell → goal p50 {:.0} ms",
        s.spec.name,
        summary.measurements,
        summary.sent,
        summary.sent_rate(),
        summary.correct,
        summary.false_sends,
        summary.total_ms.p50
    );
    Ok(RunCase { outcomes, records, saved })
}

fn opt(v: Option<f64>) -> String {
    v.map_or(String::new(), |v| format!("{v:.1}"))
}

pub(crate) fn write_outcomes(path: &Path, outcomes: &[Outcome]) -> eyre::Result<()> {
    let mut csv = String::from("selection_id,t_s,task,intended,selected,matched,sent,correct,error_mm,final_status,selection_ms,match_ms,goal_ms,total_ms,rejection\n");
    for o in outcomes {
        csv += &format!(
            "{},{:.2},{},{},{},{},{},{},{},{},{:.1},{},{},{},\"{}\"\n",
            o.selection_id,
            o.t,
            o.task,
            o.intended.as_deref().unwrap_or(""),
            o.selected.as_deref().unwrap_or(""),
            o.matched.as_deref().unwrap_or(""),
            o.sent,
            o.correct,
            opt(o.error_mm),
            o.final_status,
            o.selection_ms,
            opt(o.match_ms),
            opt(o.goal_ms),
            opt(o.total_ms),
            o.rejection.replace('"', "'")
        );
    }
    std::fs::write(path, csv)?;
    Ok(())
}

/// The cases saved in `out` with `suffix` (`.json`, `.in-process.json`):
/// the paper's first, in its order, then any others by name.
pub(crate) fn saved_slugs(out: &Path, suffix: &str) -> Vec<String> {
    let mut others: Vec<String> =
        std::fs::read_dir(out).into_iter().flatten().flatten().filter_map(|e| e.file_name().to_str()?.strip_suffix(suffix).map(str::to_string)).filter(|slug| !slug.contains('.')).collect();
    others.sort();
    let mut slugs: Vec<String> = PAPER_TABLE4.iter().map(|p| case_slug(p.0)).filter(|s| others.contains(s)).collect();
    slugs.extend(others.into_iter().filter(|s| !PAPER_TABLE4.iter().any(|p| &case_slug(p.0) == s)));
    slugs
}

fn load_cases(out: &Path) -> eyre::Result<Vec<SavedCase>> {
    let mut cases = Vec::new();
    for slug in saved_slugs(out, ".json") {
        let path = out.join(format!("{slug}.json"));
        if !path.exists() {
            continue;
        }
        cases.push(serde_json::from_str(&std::fs::read_to_string(&path)?).wrap_err_with(|| format!("{}", path.display()))?);
    }
    Ok(cases)
}

/// The in-process runs saved in `out`, beside the dataflow's, and the
/// threshold sweep (table and `threshold.png`); empty when there are none.
fn in_process_section(out: &Path) -> eyre::Result<String> {
    let mut saved = Vec::new();
    for slug in saved_slugs(out, ".in-process.json") {
        let path = out.join(format!("{slug}.in-process.json"));
        {
            saved.push(serde_json::from_str::<serde_json::Value>(&std::fs::read_to_string(&path)?).wrap_err_with(|| format!("{}", path.display()))?);
        }
    }
    if saved.is_empty() {
        return Ok(String::new());
    }
    let mut md = String::from("\n## In process: the same library code without dora\n\n");
    md += "`eyerac-eval in-process` (`scripts/eval-su --in-process`): the chain's library code on a simulated clock, configured from the same dataflow;\n";
    md += "decisions only (no transport, no latency). Beside the dataflow run of the same case:\n\n";
    md += "| case | measurements | sent % | success % | false sends | dataflow: sent % / success % / false |\n|---|---|---|---|---|---|\n";
    let dataflow = load_cases(out).unwrap_or_default();
    let mut series_sent = Vec::new();
    let mut series_ok = Vec::new();
    // Saved before the sweep could vary anything else: the inliers.
    let key = saved.first().and_then(|v| v["swept"].as_str()).unwrap_or("MATCH_MIN_INLIERS").to_string();
    let mut sweep_md = format!(
        "\n### Threshold sweep (in process): `{key}`\n\nEach selection's primary match again on its own robot frame, with `{key}` at each value: sent % of selections, success % of sent. `threshold.png` plots both.\n\n| case | {key} | sent % | success % |\n|---|---|---|---|\n"
    );
    for v in &saved {
        let s: CaseSummaryView = serde_json::from_value(v["summary"].clone())?;
        let sent = 100.0 * s.sent as f64 / s.measurements.max(1) as f64;
        let success = if s.sent == 0 { f64::NAN } else { 100.0 * s.correct as f64 / s.sent as f64 };
        let df = dataflow.iter().find(|c| c.summary["case"].as_str() == Some(s.case.as_str())).and_then(|c| serde_json::from_value::<CaseSummaryView>(c.summary.clone()).ok());
        let df = df.map_or("—".to_string(), |d| {
            let sent = 100.0 * d.sent as f64 / d.measurements.max(1) as f64;
            let ok = if d.sent == 0 { f64::NAN } else { 100.0 * d.correct as f64 / d.sent as f64 };
            format!("{} / {} / {}", f(sent), f(ok), d.false_sends)
        });
        md += &format!("| {} | {} | {} | {} | {} | {df} |\n", s.case, s.measurements, f(sent), f(success), s.false_sends);
        let (mut ps, mut po) = (Vec::new(), Vec::new());
        for p in v["sweep"].as_array().into_iter().flatten() {
            let (mi, sent, correct, n) = (
                p["value"].as_f64().or(p["min_inliers"].as_f64()).unwrap_or(f64::NAN),
                p["sent"].as_f64().unwrap_or(0.0),
                p["correct"].as_f64().unwrap_or(0.0),
                p["selections"].as_f64().unwrap_or(0.0),
            );
            let (sp, op) = (100.0 * sent / n.max(1.0), if sent > 0.0 { 100.0 * correct / sent } else { f64::NAN });
            sweep_md += &format!("| {} | {mi} | {} | {} |\n", s.case, f(sp), f(op));
            ps.push((mi, sp));
            if op.is_finite() {
                po.push((mi, op));
            }
        }
        series_sent.push((format!("{} sent %", s.case), ps));
        // Success is defined only where something was sent.
        if !po.is_empty() {
            series_ok.push((format!("{} success %", s.case), po));
        }
    }
    if let Some(v) = saved.first() {
        md += &format!("\nCommand: `{}`{}.\n", v["command"].as_str().unwrap_or_default(), v["commit"].as_str().filter(|c| !c.is_empty()).map(|c| format!(", at commit {c}")).unwrap_or_default());
    }
    let mut series = series_sent;
    series.extend(series_ok);
    plot::line_plot(&out.join("threshold.png"), &format!("in process: sent % (of selections) and success % (of sent) against {key}"), &key, &series)?;
    Ok(md + &sweep_md)
}

fn f(v: f64) -> String {
    if v.is_nan() { "—".into() } else { format!("{v:.1}") }
}

/// Scores every saved case's records again (dataflow and in process) and
/// rewrites its summary and outcomes; the sweep is kept as it was.
fn rescore(root: &Path, out: &Path) -> eyre::Result<()> {
    let embedded: serde_yaml::Value = serde_yaml::from_str(&std::fs::read_to_string(root.join("dataflow.embedded.yml"))?)?;
    // Loaded once, each with the user's frames as the Capture simulator renders them.
    let render_scale = render_scale_of(&embedded).unwrap_or(1.0);
    let mut scenarios: Vec<Scenario> = std::fs::read_dir(root.join("scenarios"))?
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "yml"))
        .filter_map(|p| Scenario::load(&p, root).ok())
        .map(|mut s| {
            s.render_scale = render_scale;
            s
        })
        .collect();
    for (suffix, records_suffix) in [(".json", ".records.jsonl"), (".in-process.json", ".in-process.records.jsonl")] {
        for slug in saved_slugs(out, suffix) {
            let path = out.join(format!("{slug}{suffix}"));
            let mut saved: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&path)?)?;
            let name = saved["summary"]["case"].as_str().unwrap_or_default().to_string();
            let Some(s) = scenarios.iter_mut().find(|s| s.spec.name == name) else {
                bail!("{}: no scenario named {name:?} in scenarios/", path.display());
            };
            let fps = saved["fps"].as_f64().unwrap_or(10.0);
            let n = saved["asked"].as_u64().unwrap_or(100) as usize;
            let records = first_selections(&read_records(&out.join(format!("{slug}{records_suffix}")))?, n);
            s.loop_s = None;
            if let Some(p) = saved["replay_passes"].as_u64() {
                s.replay_every(p as u32, fps).map_err(|e| eyre!(e))?;
            }
            let outcomes = score_case(s, &records, fps)?;
            let csv = if suffix == ".json" { format!("{slug}.outcomes.csv") } else { format!("{slug}.in-process.outcomes.csv") };
            write_outcomes(&out.join(csv), &outcomes)?;
            saved["summary"] = serde_json::to_value(CaseSummary::of(&name, &outcomes))?;
            if suffix == ".json" {
                saved["total_ms"] = serde_json::to_value(outcomes.iter().filter_map(|o| o.total_ms).collect::<Vec<_>>())?;
            }
            std::fs::write(&path, serde_json::to_string_pretty(&saved)?)?;
            eprintln!("rescored {}", path.display());
        }
    }
    Ok(())
}

fn report(out: &Path) -> eyre::Result<()> {
    let cases = load_cases(out)?;
    if cases.is_empty() && saved_slugs(out, ".in-process.json").is_empty() {
        bail!("{}: no saved cases (run `eyerac-eval run` or `in-process` first)", out.display());
    }
    let mut md = String::from("# SU cases through the real dataflow\n\n");
    md += "Produced by `eyerac-eval run` (`scripts/eval-su`), on this machine, from `dataflow.embedded.yml` with each scenario:\n";
    md += "simulated Pupil Capture over ZMQ → Pupil source → gaze cursor → matcher → localizer → the arm (dora-hub's OpenArm IK → MuJoCo → FK, headless), with feedback and monitor;\n";
    md += "the live view left out, a recorder node added on the decision edges, and the arm's task time shortened so it is free for the next look.\n";
    let detectors: std::collections::BTreeSet<&str> = cases.iter().map(|c| c.detector.as_str()).collect();
    if detectors.iter().all(|d| *d == scene_truth()) {
        md += "**Detectors are simulated** (the boxes a trained detector should find, from the scene truth; `eyerac-eval run --detectors trained` runs the shipped models instead, below their bars: models/README.md).\n";
    } else {
        md += &format!("**Detectors**: {} (`--detectors`; per case in its json).\n", detectors.into_iter().collect::<Vec<_>>().join("; "));
    }
    md += "Which robot box is the user's object is the matcher's own decision.\n\n";
    md += "Definitions: *measurements* = selections the gaze cursor made; *sent* = a goal reached the robot; *success* = sent goals for the object the user meant\n";
    md += "(by the gaze script) with the task of its pictogram; *false* = any other send. In SU3 the robot sees another table: every send is false.\n\n";
    md += "## Beside the paper's Table 4\n\n| case | selections asked | measurements (paper) | sent % (paper) | success % (paper) | false sends | selected the meant pictogram |\n|---|---|---|---|---|---|---|\n";
    let mut csv = String::from(
        "case,asked,measurements,matched,sent,sent_pct,correct,success_pct,false_sends,error_mm_p50,error_mm_p95,selection_ms_p50,match_ms_p50,match_ms_p95,goal_ms_p50,total_ms_p50,total_ms_p95,total_ms_p99,paper_measurements,paper_sent_pct,paper_success_pct\n",
    );
    println!("{:<14} {:>5} {:>13} {:>15} {:>19} {:>6}", "case", "asked", "measurements", "sent % (paper)", "success % (paper)", "false");
    for saved in &cases {
        let s: CaseSummaryView = serde_json::from_value(saved.summary.clone())?;
        // Cases beyond the paper have no figures beside them.
        let paper = PAPER_TABLE4.iter().find(|p| p.0 == s.case).copied().unwrap_or(("", 0, f64::NAN, f64::NAN));
        let sent = 100.0 * s.sent as f64 / s.measurements.max(1) as f64;
        let success = if s.sent == 0 { f64::NAN } else { 100.0 * s.correct as f64 / s.sent as f64 };
        let (p_n, p_sent, p_ok) = if paper.0.is_empty() {
            ("—".to_string(), "—".to_string(), "—".to_string())
        } else {
            (paper.1.to_string(), paper.2.to_string(), if paper.3 == 0.0 { "all false".to_string() } else { paper.3.to_string() })
        };
        md += &format!(
            "| {} | {} | {} ({}) | {} ({}) | {} ({}) | {} | {} of {} |\n",
            s.case,
            saved.asked,
            s.measurements,
            p_n,
            f(sent),
            p_sent,
            f(success),
            p_ok,
            s.false_sends,
            s.selected_right,
            s.measurements
        );
        println!("{:<14} {:>5} {:>6} ({:>4}) {:>6} ({:>5}) {:>7} ({:>9}) {:>6}", s.case, saved.asked, s.measurements, p_n, f(sent), p_sent, f(success), p_ok, s.false_sends);
        csv += &format!(
            "{},{},{},{},{},{:.1},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
            s.case,
            saved.asked,
            s.measurements,
            s.matched,
            s.sent,
            sent,
            s.correct,
            f(success),
            s.false_sends,
            f(s.error_mm.p50),
            f(s.error_mm.p95),
            f(s.selection_ms.p50),
            f(s.match_ms.p50),
            f(s.match_ms.p95),
            f(s.goal_ms.p50),
            f(s.total_ms.p50),
            f(s.total_ms.p95),
            f(s.total_ms.p99),
            paper.1,
            paper.2,
            paper.3
        );
    }
    md += &in_process_section(out)?;
    md += "\n## Per case (dataflow)\n";
    for saved in &cases {
        let s: CaseSummaryView = serde_json::from_value(saved.summary.clone())?;
        md += &format!("\n### {}\n\n{} s run at {} fps; {} matched by the matcher, {} sent, {} correct.\n\n", s.case, saved.seconds, saved.fps, s.matched, s.sent, s.correct);
        md += &format!("Command: `{}`{}.\n\n", saved.command, if saved.commit.is_empty() { String::new() } else { format!(", at commit {}", saved.commit) });
        md += "Correct sends per object (looks meant for it → correct sends): ";
        md += &s.per_object.iter().map(|(k, (n, c))| format!("{k} {n} → {c}")).collect::<Vec<_>>().join(", ");
        md += "\n\nMatcher rejections: ";
        md += &if s.rejections.is_empty() { "none".to_string() } else { s.rejections.iter().map(|(k, n)| format!("{k} × {n}")).collect::<Vec<_>>().join("; ") };
        md += &format!("\n\n3D error of correct sends (goal vs. the object's true centre): p50 {} mm, p95 {} mm (n = {}).\n\n", f(s.error_mm.p50), f(s.error_mm.p95), s.error_mm.n);
        md += "| latency, ms | n | p50 | p95 | p99 |\n|---|---|---|---|---|\n";
        for (name, sp) in [("dwell complete → selection", &s.selection_ms), ("selection → match result", &s.match_ms), ("match result → goal", &s.goal_ms), ("dwell complete → goal", &s.total_ms)]
        {
            md += &format!("| {name} | {} | {} | {} | {} |\n", sp.n, f(sp.p50), f(sp.p95), f(sp.p99));
        }
        md += "\n| node | CPU s | CPU % of one core | peak RSS MB |\n|---|---|---|---|\n";
        for u in &saved.nodes {
            md += &format!("| {} | {:.1} | {:.0} | {:.0} |\n", u.node, u.cpu_s, 100.0 * u.cpu_s / u.wall_s.max(1e-9), u.peak_rss_mb);
        }
    }
    md += "\nFiles: `summary.csv` (this table), `<case>.outcomes.csv` (every selection), `<case>.records.jsonl` (the decision messages as recorded),\n";
    md += "`<case>.json` (summary, per-node CPU and memory), `<case>.monitor.json` (every stream's rate and age), `<case>.log` (dora's log),\n`latency.png` (dwell complete → goal, all cases). CPU and memory are sampled from /proc every 0.5 s.\n";
    std::fs::write(out.join("report.md"), md)?;
    std::fs::write(out.join("summary.csv"), csv)?;
    let series: Vec<(String, Vec<f64>)> = cases.iter().map(|c| (c.summary["case"].as_str().unwrap_or_default().to_string(), c.total_ms.clone())).collect();
    plot::latency_histogram(&out.join("latency.png"), &series)?;
    println!("paper (Table 4): success in SU3 is 'all false' (every send was wrong)");
    println!("report: {}", out.join("report.md").display());
    Ok(())
}

/// The saved summary, read back (the fields the report prints).
#[derive(Deserialize)]
struct CaseSummaryView {
    case: String,
    measurements: usize,
    selected_right: usize,
    matched: usize,
    sent: usize,
    correct: usize,
    false_sends: usize,
    per_object: BTreeMap<String, (usize, usize)>,
    rejections: BTreeMap<String, usize>,
    error_mm: SpreadView,
    selection_ms: SpreadView,
    match_ms: SpreadView,
    goal_ms: SpreadView,
    total_ms: SpreadView,
}

#[derive(Deserialize)]
struct SpreadView {
    n: usize,
    #[serde(deserialize_with = "nan_or")]
    p50: f64,
    #[serde(deserialize_with = "nan_or")]
    p95: f64,
    #[serde(deserialize_with = "nan_or")]
    p99: f64,
}

/// serde_json writes NaN as null.
fn nan_or<'de, D: serde::Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
}

/// The report folder, made and absolute.
fn prepare(out: &Path) -> eyre::Result<PathBuf> {
    std::fs::create_dir_all(out)?;
    Ok(out.canonicalize()?)
}

/// `scenarios`, or the four SU cases.
fn default_cases(root: &Path, scenarios: Vec<PathBuf>) -> Vec<PathBuf> {
    if scenarios.is_empty() { ["su1", "su2", "su3-1", "su3-2"].iter().map(|n| root.join(format!("scenarios/{n}.yml"))).collect() } else { scenarios }
}

fn main() -> eyre::Result<()> {
    let root = std::env::current_dir()?;
    if !root.join("dataflow.embedded.yml").is_file() {
        bail!("run from the repository root (dataflow.embedded.yml is not in {})", root.display());
    }
    match Cli::parse().cmd {
        Cmd::Run { cases: c, detectors } => {
            let (extra, out) = (parse_envs(&c.envs)?, prepare(&c.out)?);
            for sc in &default_cases(&root, c.scenarios) {
                run_case(&root, &sc.canonicalize().wrap_err_with(|| format!("{}", sc.display()))?, c.selections, &out, c.fps, c.robot_task_s, &extra, detectors)?;
            }
            report(&out)
        }
        Cmd::Report { out, rescore: again } => {
            if again {
                rescore(&root, &out)?;
            }
            report(&out)
        }
        Cmd::InProcess { cases: c, sweep_key, sweep, boxes } => {
            for &v in &sweep {
                inproc::swept(&eyerac::matcher::MatcherConfig::default(), &sweep_key, v)?;
            }
            let (extra, out) = (parse_envs(&c.envs)?, prepare(&c.out)?);
            let trained = boxes.trained(&root)?;
            let plan = inproc::Plan {
                root: &root,
                selections: c.selections,
                out: &out,
                fps: c.fps,
                robot_task_s: c.robot_task_s,
                sweep: (&sweep_key, &sweep),
                extra: &extra,
                trained_objects: trained.as_ref(),
            };
            for sc in &default_cases(&root, c.scenarios) {
                inproc::run_case(&plan, &sc.canonicalize().wrap_err_with(|| format!("{}", sc.display()))?)?;
            }
            report(&out)
        }
        Cmd::CardFinder { seeds, scenes, tables: Tables { registry, robot_camera, user_render_scale }, out } => {
            std::fs::create_dir_all(&out)?;
            let out = out.canonicalize()?;
            let embedded: serde_yaml::Value = serde_yaml::from_str(&std::fs::read_to_string(root.join("dataflow.embedded.yml"))?)?;
            card_finder::run_all(&card_finder::Plan {
                root: &root,
                registry: &root.join(registry),
                range: &seeds,
                scenes,
                robot_camera: &robot_camera,
                user_render_scale: user_render_scale.or_else(|| render_scale_of(&embedded)).unwrap_or(1.0),
                out: &out,
            })
        }
        Cmd::RandomScenes { seeds, scenes, other_tables, selections, fps, tables: Tables { registry, robot_camera, user_render_scale }, envs, boxes, out } => {
            std::fs::create_dir_all(&out)?;
            let out = out.canonicalize()?;
            let envs = parse_envs(&envs)?;
            random_scenes::run_all(&random_scenes::Plan {
                root: &root,
                registry: &root.join(registry),
                range: &seeds,
                scenes,
                other_tables,
                selections,
                fps,
                robot_camera: &robot_camera,
                user_render_scale,
                envs: &envs,
                trained_objects: boxes.trained(&root)?,
                out: &out,
            })
        }
        Cmd::NaturalViewing { seeds, scenes, minutes, intended_every_s, fps, registry, envs, out } => {
            std::fs::create_dir_all(&out)?;
            let out = out.canonicalize()?;
            let envs = parse_envs(&envs)?;
            natural_viewing::run_all(&natural_viewing::Plan {
                root: &root,
                registry: &root.join(registry),
                range: &seeds,
                scenes,
                minutes_per_scene: minutes,
                intended_every_s,
                fps,
                envs: &envs,
                out: &out,
            })
        }
        Cmd::Arm { selections, out } => {
            std::fs::create_dir_all(&out)?;
            arm::run(&arm::Plan { root: &root, selections, out: &out.canonicalize()? })
        }
        Cmd::Faults { scenario, nodes, robot_task_s, out } => {
            std::fs::create_dir_all(&out)?;
            let nodes = if nodes.is_empty() { faults::NODES.iter().map(|n| n.to_string()).collect() } else { nodes };
            faults::run(&root, &scenario.canonicalize()?, &nodes, robot_task_s, &out.canonicalize()?)
        }
        Cmd::Latency { scenarios, selections, fps, passes, robot_frames, detectors, robot_task_s, envs, out, from_saved } => {
            let out = prepare(&out)?;
            let scenarios = if scenarios.is_empty() { ["su1", "su2", "same-pictogram"].iter().map(|n| root.join(format!("scenarios/{n}.yml"))).collect() } else { scenarios };
            let plan = latency::Plan { root: &root, scenarios, selections, fps, passes, robot_frames, detectors, robot_task_s, extra: parse_envs(&envs)?, out: &out };
            if from_saved { latency::from_saved(&plan) } else { latency::run(&plan) }.map(|_| ())
        }
        Cmd::Fuzz { messages, out } => {
            std::fs::create_dir_all(&out)?;
            fuzz::run(&root, messages, &out.canonicalize()?)
        }
        Cmd::Soak { scenario, minutes, fps, every, max_growth_mb_h, settle_s, min_delivered, out } => {
            std::fs::create_dir_all(&out)?;
            let limits = soak::Limits { max_growth_mb_h, settle_s, min_delivered };
            soak::run(&root, &scenario.canonicalize()?, minutes, fps, every, &limits, &out.canonicalize()?)
        }
    }
}

#[cfg(test)]
mod tests {
    use std::time::{Duration, Instant};

    use super::{Watched, prerender_passes_of, procs, start_of, watch_case};

    #[test]
    fn the_capture_simulators_prerender_setting_is_read_and_a_bad_one_named() {
        let with = |v: &str| serde_yaml::from_str::<serde_yaml::Value>(&format!("nodes:\n  - id: pupil-capture-sim\n    env: {{ SIM_PRERENDER_PASSES: {v} }}\n  - id: matcher\n")).unwrap();
        assert_eq!(prerender_passes_of(&with("\"2\"")).unwrap(), Some(2));
        assert_eq!(prerender_passes_of(&with("3")).unwrap(), Some(3));
        assert_eq!(prerender_passes_of(&with("\"0\"")).unwrap(), None, "0 casts live");
        assert!(prerender_passes_of(&with("two")).unwrap_err().to_string().contains("SIM_PRERENDER_PASSES"));
        let none: serde_yaml::Value = serde_yaml::from_str("nodes:\n  - id: pupil-capture-sim\n").unwrap();
        assert_eq!(prerender_passes_of(&none).unwrap(), None);
    }

    #[test]
    fn a_run_that_makes_no_selection_is_stopped_as_stalled() {
        use std::os::unix::process::CommandExt;
        let mut sleep = std::process::Command::new("sleep");
        sleep.arg("60");
        // A test run as a background job inherits SIGINT ignored (so does
        // `sleep`); `dora run` sets its own handler, the stand-in must too.
        // SAFETY: signal() is async-signal-safe; the closure touches nothing else.
        unsafe {
            sleep.pre_exec(|| {
                libc::signal(libc::SIGINT, libc::SIG_DFL);
                Ok(())
            });
        }
        let child = sleep.spawn().unwrap();
        let pid = child.id();
        let sampler = procs::Sampler::new(pid, Vec::new());
        let record = std::env::temp_dir().join(format!("eyerac-stall-{}.jsonl", std::process::id()));
        let t = Instant::now();
        let watched = watch_case("stall", child, sampler, &record, 1, Duration::from_millis(300)).unwrap();
        assert!(matches!(watched, Watched::Stalled));
        assert!(t.elapsed() < Duration::from_secs(20), "stopped in {:?}", t.elapsed());
        // The stalled run is gone, not left behind.
        assert!(!std::path::Path::new(&format!("/proc/{pid}")).exists());
    }

    #[test]
    fn a_log_of_a_dataflow_that_never_started_names_the_nodes_not_ready() {
        let log = "06:22:07 DEBUG  matcher: daemon::spawner spawning node\n06:22:07 DEBUG  openarm-mujoco: daemon::spawner spawning node\n06:22:08 INFO   matcher: daemon node is ready\n";
        assert_eq!(start_of(log), r#"the dataflow never started; nodes spawned that never said they were ready: ["openarm-mujoco"]"#);
        let started = format!("{log}06:22:15 INFO   [dora]: daemon all nodes are ready, starting dataflow\n");
        assert_eq!(start_of(&started), "the dataflow started");
    }
}
