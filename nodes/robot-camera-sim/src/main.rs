//! dora node: the robot's eye-in-hand RGB-D camera, simulated from a
//! scenario's robot view. Same outputs as the RealSense source: `color`
//! (Image), `depth` (DepthImage), `camera_info` (CameraInfo with the
//! camera's pose in the robot base frame), every frame; with
//! `--simulate-object-detector` also `detections` (Detections of each
//! colour frame from the scene's ground truth: `eyerac_sim::scene::detector`,
//! in place of a trained object model).

use std::path::PathBuf;
use std::time::{Duration, Instant};

use clap::Parser;
use dora_node_api::DoraNode;
use eyerac::pupil::clock::host_now;
use eyerac::schema::FrameRef;
use eyerac::telemetry::Counters;
use eyerac_node::{send, stop_requested};
use eyerac_sim::scene::detector::SimulatedDetector;
use eyerac_sim::scene::export::DatasetKind;
use eyerac_sim::scene::frame_clock::FrameClock;
use eyerac_sim::scene::scenario::{Scenario, repo_root_of};
use eyre::{bail, eyre};

#[derive(Parser, Debug)]
#[command(version, about = "Simulated robot RGB-D camera (scene simulator)")]
struct Args {
    /// Scenario file (scenarios/*.yml); its robot view is rendered.
    #[arg(long, env = "ROBOT_SCENARIO")]
    scenario: PathBuf,
    #[arg(long, env = "ROBOT_FPS", default_value_t = 15.0)]
    fps: f64,
    /// Also send `detections`: the simulated object detector's boxes of
    /// every colour frame (ground truth; the embedded default's stand-in
    /// for a trained model).
    #[arg(long, env = "ROBOT_OBJECT_DETECTOR", default_value_t = false)]
    simulate_object_detector: bool,
    /// The simulated detector's share of missed objects and its box-edge
    /// noise (σ, pixels).
    #[arg(long, env = "ROBOT_DETECTOR_MISS_RATE", default_value_t = 0.0)]
    detector_miss_rate: f64,
    #[arg(long, env = "ROBOT_DETECTOR_JITTER_PX", default_value_t = 0.0)]
    detector_jitter_px: f64,
    #[arg(long, env = "ROBOT_DETECTOR_SEED", default_value_t = 1)]
    detector_seed: u64,
    /// Fault injection: `START_S+LENGTH_S` (e.g. `12+3`): no frame at all
    /// in that window of its run, as a camera that dropped off the USB and
    /// came back.
    #[arg(long, env = "ROBOT_CAMERA_DROP")]
    drop: Option<String>,
    /// Develop this many frames (colour and depth, each its own sensor
    /// noise) before starting and send them in turn (0: develop every
    /// frame): at 30 fps the developing would cost the chain's cores.
    #[arg(long, env = "ROBOT_PRERENDER_FRAMES", default_value_t = 0)]
    prerender_frames: u64,
}

/// `START_S+LENGTH_S` → (start, end) seconds.
fn drop_window(s: &str) -> eyre::Result<(f64, f64)> {
    let (a, b) = s.split_once('+').ok_or_else(|| eyre!("--drop {s:?}: expected START_S+LENGTH_S"))?;
    let (a, b): (f64, f64) = (a.trim().parse()?, b.trim().parse()?);
    if !(a.is_finite() && b.is_finite() && a >= 0.0 && b > 0.0) {
        bail!("--drop {s:?}: start ≥ 0 and length > 0 seconds");
    }
    Ok((a, a + b))
}

fn main() -> eyre::Result<()> {
    let args = Args::parse();
    if !(args.fps > 0.0 && args.fps <= 90.0) {
        bail!("--fps {} out of range (0, 90]", args.fps);
    }
    let detector = if args.simulate_object_detector {
        let d = SimulatedDetector { miss_rate: args.detector_miss_rate, jitter_px: args.detector_jitter_px, seed: args.detector_seed, ..SimulatedDetector::new(DatasetKind::Objects) };
        Some(d.validate().map_err(|e| eyre!("simulated object detector: {e}"))?)
    } else {
        None
    };
    let drop = args.drop.as_deref().map(drop_window).transpose()?;
    let s = Scenario::load(&args.scenario, &repo_root_of(&args.scenario)).map_err(|e| eyre!(e))?;
    eprintln!(
        "robot-camera-sim: {} ({}), {} colour {}x{}, depth {}x{}, {} Hz",
        s.spec.name, s.spec.description, s.rgbd.name, s.rgbd.color.width, s.rgbd.color.height, s.rgbd.depth.width, s.rgbd.depth.height, args.fps
    );
    if let Some(d) = &detector {
        eprintln!("robot-camera-sim: sending detections from {}", d.model_name());
    }
    if let Some((a, b)) = drop {
        eprintln!("robot-camera-sim: injecting a drop: no frame from {a:.1} s to {b:.1} s");
    }
    let prerendered = (0..args.prerender_frames).map(|k| s.robot_messages(k, 0.0, 0.0).map(|(c, d, _)| (c, d))).collect::<Result<Vec<_>, _>>().map_err(|e| eyre!(e))?;
    if !prerendered.is_empty() {
        eprintln!("robot-camera-sim: {} frames developed ahead, sent in turn", prerendered.len());
    }
    let (mut node, mut events) = DoraNode::init_from_env()?;
    let mut counters = Counters::new("robot-camera-sim");
    let mut clock = FrameClock::new(args.fps).map_err(|e| eyre!("--fps: {e}"))?;
    let start = Instant::now();
    loop {
        let next = start + Duration::from_secs_f64(clock.next_due_s());
        if stop_requested(&mut events, next.saturating_duration_since(Instant::now())) {
            break;
        }
        // Device clock: seconds since the camera started, as a RealSense's;
        // a frame shows, and is stamped with, the instant it is taken.
        let Some(tick) = clock.take(start.elapsed().as_secs_f64()) else { continue };
        for _ in 0..tick.dropped {
            counters.event("frame-dropped-behind");
        }
        let (index, t) = (tick.index, tick.t);
        if drop.is_some_and(|(a, b)| t >= a && t < b) {
            counters.event("frame-dropped-injected");
            continue;
        }
        let (color, depth, info) = if prerendered.is_empty() {
            s.robot_messages(index, t, host_now()).map_err(|e| eyre!(e))?
        } else {
            let (mut color, mut depth) = prerendered[(index % prerendered.len() as u64) as usize].clone();
            color.frame = FrameRef { camera_id: color.frame.camera_id.clone(), frame_index: index, timestamp: t, host_timestamp: host_now() };
            depth.frame = color.frame.clone();
            (color, depth, s.camera_info(t))
        };
        send(&mut node, &mut counters, "color", &color)?;
        send(&mut node, &mut counters, "depth", &depth)?;
        send(&mut node, &mut counters, "camera_info", &info)?;
        if let Some(d) = &detector {
            send(&mut node, &mut counters, "detections", &d.detect(&s.robot_truth(index, t), color.frame.clone()))?;
        }
        if let Some(line) = counters.progress() {
            eprintln!("{line}");
        }
    }
    println!("{}", counters.summary_line());
    Ok(())
}
