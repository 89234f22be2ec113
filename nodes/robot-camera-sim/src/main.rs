//! dora node: the robot's eye-in-hand RGB-D camera, simulated from a
//! scenario's robot view. Same outputs as the RealSense source: `color`
//! (Image), `depth` (DepthImage), `camera_info` (CameraInfo with the
//! camera's pose in the robot base frame), every frame.

use std::path::PathBuf;
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

use clap::Parser;
use dora_node_api::dora_core::config::DataId;
use dora_node_api::{DoraNode, Event, MetadataParameters, TryRecvError};
use eyerac::scene::scenario::{Scenario, repo_root_of};
use eyerac::schema::Message;
use eyerac::telemetry::Counters;
use eyre::{Context, bail, eyre};

#[derive(Parser, Debug)]
#[command(version, about = "Simulated robot RGB-D camera (scene simulator)")]
struct Args {
    /// Scenario file (scenarios/*.yml); its robot view is rendered.
    #[arg(long, env = "ROBOT_SCENARIO")]
    scenario: PathBuf,
    #[arg(long, env = "ROBOT_FPS", default_value_t = 15.0)]
    fps: f64,
}

fn main() -> eyre::Result<()> {
    let args = Args::parse();
    if !(args.fps > 0.0 && args.fps <= 90.0) {
        bail!("--fps {} out of range (0, 90]", args.fps);
    }
    let s = Scenario::load(&args.scenario, &repo_root_of(&args.scenario)).map_err(|e| eyre!(e))?;
    eprintln!(
        "robot-camera-sim: {} ({}), {} colour {}x{}, depth {}x{}, {} Hz",
        s.spec.name, s.spec.description, s.rgbd.name, s.rgbd.color.width, s.rgbd.color.height, s.rgbd.depth.width, s.rgbd.depth.height, args.fps
    );
    let (mut node, mut events) = DoraNode::init_from_env()?;
    let mut counters = Counters::new("robot-camera-sim");
    let period = Duration::from_secs_f64(1.0 / args.fps);
    let start = Instant::now();
    let mut next = start;
    let mut index = 0u64;
    loop {
        let wait = next.saturating_duration_since(Instant::now());
        if !wait.is_zero() {
            if let Some(Event::Stop(_)) = events.recv_timeout(wait) {
                break;
            }
        }
        match events.try_recv() {
            Ok(Event::Stop(_)) | Err(TryRecvError::Closed) => break,
            Ok(_) | Err(TryRecvError::Empty) => {}
        }
        if Instant::now() < next {
            continue;
        }
        // Device clock: seconds since the camera started, as a RealSense's.
        let t = start.elapsed().as_secs_f64();
        let host_t = SystemTime::now().duration_since(UNIX_EPOCH).map(|d| d.as_secs_f64()).unwrap_or(0.0);
        let (color, depth, info) = s.robot_messages(index, t, host_t).map_err(|e| eyre!(e))?;
        for (id, array) in [("color", color.to_arrow()), ("depth", depth.to_arrow()), ("camera_info", info.to_arrow())] {
            node.send_output(DataId::from(id.to_string()), MetadataParameters::default(), array).wrap_err_with(|| format!("send {id}"))?;
            counters.sent(id);
        }
        index += 1;
        // Late frames are not caught up: a camera drops, it does not burst.
        next += period;
        if next < Instant::now() {
            counters.event("render-overrun");
            next = Instant::now() + period;
        }
        if let Some(line) = counters.progress() {
            eprintln!("{line}");
        }
    }
    println!("{}", counters.summary_line());
    Ok(())
}
