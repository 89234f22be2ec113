//! The simulated cameras' models, one place for each: Pupil Core's world
//! camera and an Intel RealSense D455 (colour + depth with their own
//! intrinsics and the depth→colour extrinsics, as the device reports them).

use super::camera::{Iso, pose_from, to_schema_pose, to_schema_transform};
use crate::SimError;
use eyerac::schema::{CameraInfo, Intrinsics};

fn pinhole(width: u32, height: u32, fx: f64, fy: f64, ppx: f64, ppy: f64) -> Intrinsics {
    Intrinsics { width, height, fx, fy, ppx, ppy, model: "none".into(), coeffs: vec![0.0; 5] }
}

/// Pupil Core's 1280×720 world camera (Pupil Capture's default intrinsics,
/// rounded; lens distortion left out of the simulation).
pub fn pupil_core_world() -> Intrinsics {
    pinhole(1280, 720, 829.4, 799.6, 640.0, 360.0)
}

/// An RGB-D camera: both streams, extrinsics, noise model.
#[derive(Debug, Clone)]
pub struct RgbdModel {
    pub name: String,
    pub color: Intrinsics,
    pub depth: Intrinsics,
    /// Depth camera frame → colour camera frame.
    pub color_from_depth: Iso,
    /// Metres per depth unit.
    pub depth_scale: f32,
    /// Stereo baseline (m) and subpixel disparity noise (px), for σ(z) = z²·σd/(f·B).
    pub baseline_m: f64,
    pub subpixel_px: f64,
    pub min_z_m: f64,
    pub max_z_m: f64,
}

impl RgbdModel {
    /// Depth noise standard deviation at `z_m`, metres.
    pub fn sigma_z(&self, z_m: f64) -> f64 {
        z_m * z_m * self.subpixel_px / (self.depth.fx * self.baseline_m)
    }
}

impl RgbdModel {
    /// What a RealSense source reports for this camera, with the colour
    /// camera's pose in the robot base frame when known.
    pub fn camera_info(&self, color_pose: Option<&Iso>, timestamp: f64) -> CameraInfo {
        CameraInfo {
            camera_id: "robot".into(),
            color: self.color.clone(),
            depth: self.depth.clone(),
            color_from_depth: to_schema_transform(&self.color_from_depth),
            depth_scale: self.depth_scale,
            base_from_camera: color_pose.map(to_schema_pose),
            timestamp,
        }
    }
}

/// Intel RealSense D455 at the two colour resolutions the issue asks for.
/// Values are typical of a factory-calibrated unit (the colour sensor sits
/// 59 mm from the left imager, which is the depth frame's origin).
pub fn d455(name: &str) -> Result<RgbdModel, SimError> {
    let (color, depth) = match name {
        "d455-640x480" => (pinhole(640, 480, 386.2, 385.8, 321.4, 238.6), pinhole(640, 480, 390.4, 390.4, 319.2, 241.3)),
        "d455-1280x720" => (pinhole(1280, 720, 643.7, 643.0, 642.3, 357.8), pinhole(848, 480, 424.6, 424.6, 423.1, 240.9)),
        other => return Err(SimError::invalid(format!("RGB-D camera {other:?}"), "unknown (d455-640x480, d455-1280x720)")),
    };
    Ok(RgbdModel {
        name: name.into(),
        color,
        depth,
        color_from_depth: pose_from([-0.0591, 0.0002, 0.0004], [0.08, -0.12, 0.05]),
        depth_scale: 0.001,
        baseline_m: 0.095,
        subpixel_px: 0.08,
        min_z_m: 0.4,
        max_z_m: 6.0,
    })
}

/// The user's head camera by name.
pub fn head_camera(name: &str) -> Result<Intrinsics, SimError> {
    match name {
        "pupil-core-world-1280x720" => Ok(pupil_core_world()),
        other => Err(SimError::invalid(format!("head camera {other:?}"), "unknown (pupil-core-world-1280x720)")),
    }
}
