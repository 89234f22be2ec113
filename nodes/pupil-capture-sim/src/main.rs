//! Pupil Capture simulator. Runs standalone (`eyerac-pupil-capture-sim
//! --help`) or as a node of the embedded-default dataflow, where it serves
//! Pupil Remote on loopback and stops with the dataflow. Like the real
//! Capture, its frames and fixations are reached over ZMQ; its one dora
//! output, with `--simulate-pictogram-detector` on a scenario, is
//! `pictograms` (Detections of each world frame from the scene's ground
//! truth: `eyerac_sim::scene::detector`, in place of a trained pictogram model).

use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, sync_channel};
use std::time::Duration;

use clap::Parser;
use dora_node_api::DoraNode;
use eyerac::pupil::clock::host_now;
use eyerac::schema::FrameRef;
use eyerac::telemetry::Counters;
use eyerac_sim::capture::{FixationParams, GazeScript, ScriptedWorld, SimConfig, SimServer, WorldCamera, WorldFeed, WorldFrames, WorldTruth};
use eyerac_sim::scene::detector::SimulatedDetector;
use eyerac_sim::scene::export::DatasetKind;
use eyerac_sim::scene::scenario::{Prerendered, Scenario, UserView, repo_root_of};
use eyre::{bail, eyre};

#[derive(Parser, Debug)]
#[command(version, about = "Pupil Capture simulator (wire-exact Pupil Remote, frames, fixations)")]
struct Args {
    /// Address to bind (keep it on loopback unless you mean otherwise).
    #[arg(long, env = "SIM_HOST", default_value = "127.0.0.1")]
    host: String,
    /// Pupil Remote port (0: any free port, printed at start).
    #[arg(long, env = "SIM_PORT", default_value_t = 50020)]
    port: u16,
    /// World frames: an image file or a folder of png/jpg frames (default: test pattern).
    #[arg(long, env = "SIM_WORLD")]
    world: Option<PathBuf>,
    /// Test-pattern size, when no --world is given.
    #[arg(long, env = "SIM_WIDTH", default_value_t = 1280)]
    width: u32,
    #[arg(long, env = "SIM_HEIGHT", default_value_t = 720)]
    height: u32,
    /// Gaze script (YAML); default: a steady look at the centre.
    #[arg(long, env = "SIM_GAZE")]
    gaze: Option<PathBuf>,
    /// A scene-simulator scenario (scenarios/*.yml): frames rendered from the
    /// user's head and gaze from its looks; replaces --world and --gaze.
    #[arg(long, env = "SIM_SCENARIO", conflicts_with_all = ["world", "gaze"])]
    scenario: Option<PathBuf>,
    /// Share of the world camera's resolution a scenario is ray-cast at
    /// before scaling up (full-resolution frames cost ~160 ms on 2 cores).
    #[arg(long, env = "SIM_RENDER_SCALE", default_value_t = 0.5)]
    render_scale: f64,
    /// With a scenario: cast the frames of this many passes of its gaze
    /// script before serving, then serve them in a loop (head, gaze and
    /// truth repeat with them); 0: cast every frame live. At 30 fps the
    /// live ray tracing alone would take the chain's cores.
    #[arg(long, env = "SIM_PRERENDER_PASSES", default_value_t = 0, requires = "scenario")]
    prerender_passes: u32,
    #[arg(long, env = "SIM_FPS", default_value_t = 30.0)]
    fps: f64,
    #[arg(long, env = "SIM_SEED", default_value_t = 1)]
    seed: u64,
    /// Also publish gaze datums (gaze.2d.01.).
    #[arg(long, env = "SIM_PUBLISH_GAZE", default_value_t = false)]
    publish_gaze: bool,
    /// Fixation detector max dispersion (deg) and min duration (ms), as Pupil's defaults.
    #[arg(long, default_value_t = 3.0)]
    max_dispersion: f64,
    #[arg(long, default_value_t = 300.0)]
    min_duration_ms: f64,
    /// Stop after this many world frames.
    #[arg(long)]
    max_frames: Option<u64>,
    /// Under dora, with a scenario: send `pictograms`, the simulated
    /// pictogram detector's Detections of every world frame (ground truth;
    /// the embedded default's stand-in for a trained model).
    #[arg(long, env = "SIM_PICTOGRAM_DETECTOR", default_value_t = false, requires = "scenario")]
    simulate_pictogram_detector: bool,
    /// The simulated detector's share of missed pictograms and its box-edge
    /// noise (σ, pixels).
    #[arg(long, env = "SIM_DETECTOR_MISS_RATE", default_value_t = 0.0)]
    detector_miss_rate: f64,
    #[arg(long, env = "SIM_DETECTOR_JITTER_PX", default_value_t = 0.0)]
    detector_jitter_px: f64,
    /// Camera id the frames get downstream (the Pupil source's PUPIL_CAMERA_ID).
    #[arg(long, env = "SIM_CAMERA_ID", default_value = "world")]
    camera_id: String,
}

fn main() -> eyre::Result<()> {
    let args = Args::parse();
    if !(args.fps > 0.0 && args.fps <= 240.0) {
        bail!("--fps {} out of range (0, 240]", args.fps);
    }
    let world: Box<dyn WorldFeed> = match &args.scenario {
        Some(p) => {
            let mut s = Scenario::load(p, &repo_root_of(p)).map_err(|e| eyre!(e))?;
            if !(args.render_scale > 0.0 && args.render_scale <= 1.0) {
                bail!("--render-scale {} out of range (0, 1]", args.render_scale);
            }
            s.render_scale = args.render_scale;
            println!("pupil-capture-sim: scenario {} ({})", s.spec.name, s.spec.description);
            if args.prerender_passes > 0 {
                let started = std::time::Instant::now();
                let p = Prerendered::new(s, args.prerender_passes, args.fps).map_err(|e| eyre!(e))?;
                println!("pupil-capture-sim: {} frames ({} passes of the gaze script) cast ahead in {:.1} s, served in a loop", p.len(), args.prerender_passes, started.elapsed().as_secs_f64());
                Box::new(p)
            } else {
                Box::new(UserView(s))
            }
        }
        None => {
            let frames = match &args.world {
                Some(p) => WorldFrames::from_path(p).map_err(|e| eyre!(e))?,
                None => WorldFrames::Pattern { width: args.width, height: args.height },
            };
            let gaze = match &args.gaze {
                Some(p) => GazeScript::load(p).map_err(|e| eyre!(e))?,
                None => GazeScript::centre(),
            };
            Box::new(ScriptedWorld::new(frames, gaze, WorldCamera::default(), args.seed))
        }
    };
    let under_dora = std::env::var_os("DORA_NODE_CONFIG").is_some();
    let detector = if args.simulate_pictogram_detector {
        if !under_dora {
            bail!("--simulate-pictogram-detector sends a dora output: run this as a dataflow node");
        }
        let d = SimulatedDetector { miss_rate: args.detector_miss_rate, jitter_px: args.detector_jitter_px, seed: args.seed, ..SimulatedDetector::new(DatasetKind::Pictograms) };
        Some(d.validate().map_err(|e| eyre!("simulated pictogram detector: {e}"))?)
    } else {
        None
    };
    // A few frames of slack: the dora side converts and sends at once.
    let (truth_tx, truth_rx) = sync_channel(8);
    let cfg = SimConfig {
        host: args.host,
        remote_port: args.port,
        fps: args.fps,
        world,
        fixation: FixationParams { max_dispersion_deg: args.max_dispersion, min_duration_s: args.min_duration_ms / 1000.0 },
        publish_gaze: args.publish_gaze,
        max_frames: args.max_frames,
        truth: detector.map(|_| truth_tx),
        ..SimConfig::default()
    };
    let mut server = SimServer::bind(cfg).map_err(|e| eyre!(e))?;
    println!("pupil-capture-sim: Pupil Remote on port {} (SUB_PORT {}, PUB_PORT {})", server.remote_port(), server.sub_port(), server.pub_port());
    if let Some(d) = &detector {
        println!("pupil-capture-sim: sending pictograms from {}", d.model_name());
    }
    let stop = Arc::new(AtomicBool::new(false));
    let dora = if under_dora {
        // Under dora: stop when the dataflow stops; send the detector's output.
        let (node, events) = DoraNode::init_from_env()?;
        let stop = stop.clone();
        let camera_id = args.camera_id.clone();
        Some(std::thread::spawn(move || dora_side(node, events, truth_rx, detector, &camera_id, &stop)))
    } else {
        None
    };
    let stats = server.run(&stop);
    stop.store(true, Ordering::Relaxed);
    let stats = stats.map_err(|e| eyre!(e))?;
    println!("pupil-capture-sim: stopped after {stats:?}");
    if let Some(t) = dora {
        t.join().map_err(|_| eyre!("dora thread panicked"))??;
    }
    Ok(())
}

/// The dora half: watches for `Stop` (or the stream closing), and turns
/// each world frame's truth into the simulated detector's `pictograms`.
/// However it ends, it stops the simulator too.
fn dora_side(mut node: DoraNode, mut events: dora_node_api::EventStream, truth: Receiver<WorldTruth>, detector: Option<SimulatedDetector>, camera_id: &str, stop: &AtomicBool) -> eyre::Result<()> {
    let mut counters = Counters::new("pupil-capture-sim");
    let mut serve = || -> eyre::Result<()> {
        while !stop.load(Ordering::Relaxed) {
            if eyerac_node::stop_requested(&mut events, Duration::from_millis(10)) {
                return Ok(());
            }
            while let (Ok(t), Some(d)) = (truth.try_recv(), &detector) {
                let frame = FrameRef { camera_id: camera_id.to_string(), frame_index: t.index, timestamp: t.timestamp, host_timestamp: host_now() };
                eyerac_node::send(&mut node, &mut counters, "pictograms", &d.detect(&t.truth, frame))?;
            }
        }
        Ok(())
    };
    let result = serve();
    stop.store(true, Ordering::Relaxed);
    if detector.is_some() {
        println!("{}", counters.summary_line());
    }
    result
}
