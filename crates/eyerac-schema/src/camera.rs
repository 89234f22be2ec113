//! The camera model: intrinsics and the RGB-D camera's `CameraInfo`.

use super::*;

/// Pinhole intrinsics with lens distortion, in the pixel grid of `width`×`height`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Intrinsics {
    pub width: u32,
    pub height: u32,
    pub fx: f64,
    pub fy: f64,
    pub ppx: f64,
    pub ppy: f64,
    /// `none`, `brown_conrady`, `inverse_brown_conrady`, `modified_brown_conrady`
    /// (librealsense's names).
    pub model: String,
    /// k1, k2, p1, p2, k3.
    pub coeffs: Vec<f64>,
}

impl Nested for Intrinsics {
    fn to_row(&self) -> Row {
        Row::new()
            .u32("width", self.width)
            .u32("height", self.height)
            .f64("fx", self.fx)
            .f64("fy", self.fy)
            .f64("ppx", self.ppx)
            .f64("ppy", self.ppy)
            .str("model", &self.model)
            .f64s("coeffs", &self.coeffs)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        Ok(Self { width: r.u32("width")?, height: r.u32("height")?, fx: r.f64("fx")?, fy: r.f64("fy")?, ppx: r.f64("ppx")?, ppy: r.f64("ppy")?, model: r.str("model")?, coeffs: r.f64s("coeffs")? })
    }
}

/// The RGB-D camera's model: both streams' intrinsics, the depth→colour
/// extrinsics and, when known, the camera pose in the robot base frame.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct CameraInfo {
    pub camera_id: String,
    pub color: Intrinsics,
    pub depth: Intrinsics,
    /// Maps points from the depth camera frame to the colour camera frame.
    pub color_from_depth: Transform,
    pub depth_scale: f32,
    /// Colour camera pose in the robot base frame (eye-in-hand chain), if known.
    pub base_from_camera: Option<Pose>,
    pub timestamp: f64,
}

impl Nested for CameraInfo {
    fn to_row(&self) -> Row {
        Row::new()
            .str("camera_id", &self.camera_id)
            .child("color", &self.color)
            .child("depth", &self.depth)
            .child("color_from_depth", &self.color_from_depth)
            .f32("depth_scale", self.depth_scale)
            .opt_child("base_from_camera", self.base_from_camera.as_ref())
            .f64("timestamp", self.timestamp)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        Ok(Self {
            camera_id: r.str("camera_id")?,
            color: r.child("color")?,
            depth: r.child("depth")?,
            color_from_depth: r.child("color_from_depth")?,
            depth_scale: r.f32("depth_scale")?,
            base_from_camera: r.opt_child("base_from_camera")?,
            timestamp: r.f64("timestamp")?,
        })
    }
}

impl Message for CameraInfo {
    const URN: &'static str = "eyerac/v1/CameraInfo";
}
