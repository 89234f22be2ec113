//! dora node: the robot's RGB-D camera. Outputs `color` (Image, bgr8),
//! `depth` (DepthImage, mono16), `camera_info` (CameraInfo), every frame —
//! the outputs of `robot-camera-sim`. `--live` captures from an Intel
//! RealSense (built with `--features live`, which needs librealsense; see
//! docs/localizer.md, "RealSense source"); `--replay DIR` plays a recorded
//! session folder (`eyerac::session`: what `eyerac-scene render` or a real
//! run writes) at its recorded pace.

#[cfg(feature = "live")]
mod live;

use std::path::PathBuf;
use std::time::Duration;

use clap::Parser;
use eyerac::session::RobotRecording;
use eyerac::session_replay::RobotReplay;
use eyre::{Context, bail, eyre};

#[derive(Parser, Debug)]
#[command(version, about = "Robot RGB-D camera: live RealSense capture, or replay of a recorded session folder")]
struct Args {
    /// Capture from a RealSense device (needs a build with `--features live`).
    #[arg(long, env = "REALSENSE_LIVE", default_value_t = false)]
    live: bool,
    /// Serial number of the device to open (default, or empty: the first found).
    #[arg(long, env = "REALSENSE_SERIAL")]
    serial: Option<String>,
    /// `camera_id` of every frame.
    #[arg(long, env = "REALSENSE_CAMERA_ID", default_value = "robot")]
    camera_id: String,
    /// Colour and depth resolution, `WIDTHxHEIGHT`, and the rate (Hz).
    #[arg(long, env = "REALSENSE_COLOR", default_value = "640x480")]
    color: String,
    #[arg(long, env = "REALSENSE_DEPTH", default_value = "640x480")]
    depth: String,
    #[arg(long, env = "REALSENSE_FPS", default_value_t = 30)]
    fps: usize,
    /// Session folder (camera_info.json, robot/color, robot/depth, robot.jsonl).
    #[arg(long, env = "REALSENSE_REPLAY")]
    replay: Option<PathBuf>,
    /// Start again at the end (device time and frame index keep increasing).
    #[arg(long, env = "REALSENSE_LOOP", default_value_t = false)]
    r#loop: bool,
    /// Playback speed relative to the recording.
    #[arg(long, env = "REALSENSE_SPEED", default_value_t = 1.0)]
    speed: f64,
}

fn resolution(s: &str) -> eyre::Result<(usize, usize)> {
    let (w, h) = s.split_once('x').ok_or_else(|| eyre!("{s:?}: expected WIDTHxHEIGHT"))?;
    let (w, h): (usize, usize) = (w.parse().wrap_err_with(|| format!("{s:?}"))?, h.parse().wrap_err_with(|| format!("{s:?}"))?);
    if w == 0 || h == 0 {
        bail!("{s:?}: empty image");
    }
    Ok((w, h))
}

#[cfg(feature = "live")]
fn run_live(args: &Args) -> eyre::Result<()> {
    let live = live::LiveArgs {
        serial: args.serial.clone().filter(|s| !s.trim().is_empty()),
        camera_id: args.camera_id.clone(),
        color: resolution(&args.color)?,
        depth: resolution(&args.depth)?,
        fps: args.fps,
    };
    // Tried once before joining the dataflow, so that what is (not) there
    // is said first; the node stays up and retries either way.
    let first = match live::open(&live) {
        Ok(c) => Some(c),
        Err(e) => {
            eprintln!("realsense-source: {e:#}; retrying with backoff");
            None
        }
    };
    let (mut node, mut events) = dora_node_api::DoraNode::init_from_env()?;
    let mut counters = eyerac::telemetry::Counters::new("realsense-source");
    let r = live::run(&live, first, &mut node, &mut events, &mut counters);
    println!("{}", counters.summary_line());
    r
}

#[cfg(not(feature = "live"))]
fn run_live(args: &Args) -> eyre::Result<()> {
    // Checked anyway, so that a configuration error is found before the SDK is.
    let _ = (resolution(&args.color)?, resolution(&args.depth)?, args.fps);
    bail!(
        "--live: this build has no RealSense support; build the node's `--features live` where librealsense is installed: `cargo build --release --workspace --locked --features eyerac-realsense-source/live` (docs/localizer.md)"
    )
}

fn main() -> eyre::Result<()> {
    let args = Args::parse();
    if args.live {
        if args.replay.is_some() {
            bail!("--live and --replay: choose one");
        }
        return run_live(&args);
    }
    let Some(dir) = args.replay else {
        bail!("give --live (a RealSense device) or --replay DIR (a recorded session folder)");
    };
    let replay = RobotReplay::new(RobotRecording::open(&dir).map_err(|e| eyre!(e))?, args.speed, args.r#loop).map_err(|e| eyre!("--{e}"))?;
    let (rec, length_s) = (replay.recording(), replay.length_s());
    let (c, d) = (&rec.camera.color, &rec.camera.depth);
    eprintln!("realsense-source: replaying {} ({} frames, {length_s:.1} s, colour {}x{}, depth {}x{})", dir.display(), rec.len(), c.width, c.height, d.width, d.height);
    // Each poll waits at most 20 ms, so a stop is seen within that.
    eyerac_node::run_source(replay, Duration::from_millis(20))
}
