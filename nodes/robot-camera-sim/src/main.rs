//! dora node: the robot's eye-in-hand RGB-D camera, simulated from a
//! scenario's robot view. Same outputs as the RealSense source: `color`
//! (Image), `depth` (DepthImage), `camera_info` (CameraInfo with the
//! camera's pose in the robot base frame), every frame; with
//! `--object-detector` also `detections` (Detections of each colour frame
//! from the scene's ground truth, in place of a trained object model).
//! Logic and settings in `eyerac_sim::scene::robot_camera` (its `Source`).

use std::time::Duration;

use eyerac_sim::scene::robot_camera::{RobotCamera, RobotCameraSettings};
use eyre::eyre;

fn main() -> eyre::Result<()> {
    let about = "Simulated robot RGB-D camera (scene simulator)";
    let given = eyerac_node::args::from_process(env!("CARGO_PKG_NAME"), about, &RobotCameraSettings::settings());
    let (camera, lines) = RobotCamera::new(RobotCameraSettings::from_settings(given)?).map_err(|e| eyre!(e))?;
    for line in lines {
        eprintln!("robot-camera-sim: {line}");
    }
    // Each poll waits at most 5 ms past a frame's due time, so a stop is seen within that.
    eyerac_node::run_source(camera, Duration::from_millis(5))
}
