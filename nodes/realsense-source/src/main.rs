//! dora node: the robot's RGB-D camera. Outputs `color` (Image, bgr8),
//! `depth` (DepthImage, mono16), `camera_info` (CameraInfo), every frame —
//! the outputs of `robot-camera-sim`. `--live` captures from an Intel
//! RealSense (built with `--features live`, which needs librealsense; see
//! docs/localizer.md, "RealSense source"); `--replay DIR` plays a recorded
//! session folder (`eyerac::session`: what `eyerac-scene render` or a real
//! run writes) at its recorded pace. Settings declared in
//! `eyerac::realsense::SourceMode`: this node's flags and the README's table.

#[cfg(feature = "live")]
mod live;

use std::time::Duration;

use eyerac::realsense::SourceMode;
use eyerac::session::RobotRecording;
use eyerac::session_replay::RobotReplay;
use eyre::eyre;

fn main() -> eyre::Result<()> {
    let about = "Robot RGB-D camera: live RealSense capture, or replay of a recorded session folder";
    let given = eyerac_node::args::from_process(env!("CARGO_PKG_NAME"), about, &SourceMode::settings());
    let (dir, speed, looped) = match SourceMode::from_settings(given).map_err(|e| eyre!(e))? {
        #[cfg(feature = "live")]
        SourceMode::Live(settings) => return live::run_node(&settings),
        #[cfg(not(feature = "live"))]
        SourceMode::Live(_) => eyre::bail!(
            "--live: this build has no RealSense support; build the node's `--features live` where librealsense is installed: `cargo build --release --workspace --locked --features eyerac-realsense-source/live` (docs/localizer.md)"
        ),
        SourceMode::Replay { dir, speed, looped } => (dir, speed, looped),
    };
    let replay = RobotReplay::new(RobotRecording::open(&dir).map_err(|e| eyre!(e))?, speed, looped)?;
    let (rec, length_s) = (replay.recording(), replay.length_s());
    let (c, d) = (&rec.camera.color, &rec.camera.depth);
    eprintln!("realsense-source: replaying {} ({} frames, {length_s:.1} s, colour {}x{}, depth {}x{})", dir.display(), rec.len(), c.width, c.height, d.width, d.height);
    // Each poll waits at most 20 ms, so a stop is seen within that.
    eyerac_node::run_source(replay, Duration::from_millis(20))
}
