//! The EyeRAC message schema: the one place that defines what travels between
//! nodes and operators, as Rust types and as Arrow structs.
//!
//! Each message is a single-row Arrow `Struct` whose dora type URN is declared
//! in `types/eyerac/v1.yml`; a contract test checks that the two agree field for
//! field. Std-compatible messages (`Image`, `Detections`, `PointCloud`, `Pose`)
//! are supersets of dora's `std/` types, so std consumers can read them.
//!
//! Conventions:
//! - `timestamp` is seconds on the *source device's* clock (Pupil time for the
//!   eye tracker, the camera's clock for the robot camera); `host_timestamp` is
//!   the same instant on this host's Unix clock, from the source's offset estimate.
//! - Boxes are in pixels of the frame named by the message's `frame`, origin top-left,
//!   `x`/`y` the top-left corner.
//! - Image data is row-major; `bgr8`/`rgb8` 3 bytes, `mono8` 1, `mono16` 2 (little-endian).

mod row;

use arrow_buffer::Buffer;
pub use row::{Message, Nested, Reader, Row, SchemaError};

/// Which frame of which camera a message is about.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FrameRef {
    pub camera_id: String,
    pub frame_index: u64,
    /// Seconds, source device clock.
    pub timestamp: f64,
    /// Seconds, host Unix clock.
    pub host_timestamp: f64,
}

impl Nested for FrameRef {
    fn to_row(&self) -> Row {
        Row::new().str("camera_id", &self.camera_id).u64("frame_index", self.frame_index).f64("timestamp", self.timestamp).f64("host_timestamp", self.host_timestamp)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        Ok(Self { camera_id: r.str("camera_id")?, frame_index: r.u64("frame_index")?, timestamp: r.f64("timestamp")?, host_timestamp: r.f64("host_timestamp")? })
    }
}

/// Pixel encodings the pipeline understands.
pub mod encoding {
    pub const BGR8: &str = "bgr8";
    pub const RGB8: &str = "rgb8";
    pub const MONO8: &str = "mono8";
    pub const MONO16: &str = "mono16";

    /// Bytes per pixel, or `None` for an encoding we do not handle.
    pub fn bytes_per_pixel(encoding: &str) -> Option<usize> {
        match encoding {
            BGR8 | RGB8 => Some(3),
            MONO8 => Some(1),
            MONO16 => Some(2),
            _ => None,
        }
    }
}

/// A raw image (superset of `std/media/v1/Image`).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Image {
    pub width: u32,
    pub height: u32,
    pub encoding: String,
    pub data: Buffer,
    pub frame: FrameRef,
}

impl Image {
    /// Checks that the encoding is known and `data` holds exactly one image.
    /// Consumers call this before touching pixels, so a truncated frame is a
    /// logged drop, not an out-of-bounds read.
    pub fn validate(&self) -> Result<(), SchemaError> {
        let bpp = encoding::bytes_per_pixel(&self.encoding).ok_or_else(|| SchemaError::Invalid { field: "encoding".into(), reason: format!("unsupported encoding `{}`", self.encoding) })?;
        if self.width == 0 || self.height == 0 {
            return Err(SchemaError::Invalid { field: "width/height".into(), reason: format!("empty image {}x{}", self.width, self.height) });
        }
        let expected = buffer_len(self.width, self.height, bpp)
            .ok_or_else(|| SchemaError::Invalid { field: "width/height".into(), reason: format!("{}x{} {} does not fit in memory", self.width, self.height, self.encoding) })?;
        if self.data.len() != expected {
            return Err(SchemaError::Invalid { field: "data".into(), reason: format!("{} bytes for a {}x{} {} image, expected {expected}", self.data.len(), self.width, self.height, self.encoding) });
        }
        Ok(())
    }
}

impl Nested for Image {
    fn to_row(&self) -> Row {
        Row::new().u32("width", self.width).u32("height", self.height).str("encoding", &self.encoding).bytes("data", &self.data).child("frame", &self.frame)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        Ok(Self { width: r.u32("width")?, height: r.u32("height")?, encoding: r.str("encoding")?, data: r.bytes("data")?, frame: r.child("frame")? })
    }
}
impl Message for Image {
    const URN: &'static str = "eyerac/v1/Image";
}

/// A depth image: `mono16` little-endian units of `depth_scale` metres
/// (superset of `std/media/v1/Image`). Zero means no depth.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct DepthImage {
    pub width: u32,
    pub height: u32,
    pub encoding: String,
    pub data: Buffer,
    /// Metres per depth unit (RealSense D4xx default 0.001).
    pub depth_scale: f32,
    pub frame: FrameRef,
}

impl DepthImage {
    pub fn validate(&self) -> Result<(), SchemaError> {
        if self.encoding != encoding::MONO16 {
            return Err(SchemaError::Invalid { field: "encoding".into(), reason: format!("depth must be mono16, got `{}`", self.encoding) });
        }
        if !(self.depth_scale.is_finite() && self.depth_scale > 0.0) {
            return Err(SchemaError::Invalid { field: "depth_scale".into(), reason: format!("{} is not a positive scale", self.depth_scale) });
        }
        let expected = buffer_len(self.width, self.height, 2)
            .ok_or_else(|| SchemaError::Invalid { field: "width/height".into(), reason: format!("{}x{} depth image does not fit in memory", self.width, self.height) })?;
        if self.data.len() != expected || expected == 0 {
            return Err(SchemaError::Invalid { field: "data".into(), reason: format!("{} bytes for a {}x{} depth image, expected {expected}", self.data.len(), self.width, self.height) });
        }
        Ok(())
    }

    /// A mono16 depth image from its samples (device units, row-major).
    pub fn from_units(width: u32, height: u32, units: &[u16], depth_scale: f32, frame: FrameRef) -> Self {
        let bytes: Vec<u8> = units.iter().flat_map(|v| v.to_le_bytes()).collect();
        Self { width, height, encoding: encoding::MONO16.into(), data: Buffer::from_vec(bytes), depth_scale, frame }
    }

    /// Raw depth units at pixel (u, v); `None` outside the image.
    pub fn raw_at(&self, u: u32, v: u32) -> Option<u16> {
        if u >= self.width || v >= self.height {
            return None;
        }
        let i = buffer_len(v, self.width, 2)?.checked_add(2 * u as usize)?;
        let bytes = self.data.get(i..i.checked_add(2)?)?;
        Some(u16::from_le_bytes([bytes[0], bytes[1]]))
    }
}

impl Nested for DepthImage {
    fn to_row(&self) -> Row {
        Row::new().u32("width", self.width).u32("height", self.height).str("encoding", &self.encoding).bytes("data", &self.data).f32("depth_scale", self.depth_scale).child("frame", &self.frame)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        Ok(Self { width: r.u32("width")?, height: r.u32("height")?, encoding: r.str("encoding")?, data: r.bytes("data")?, depth_scale: r.f32("depth_scale")?, frame: r.child("frame")? })
    }
}
impl Message for DepthImage {
    const URN: &'static str = "eyerac/v1/DepthImage";
}

/// `std/math/v1/Vector3`.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Vector3 {
    pub x: f64,
    pub y: f64,
    pub z: f64,
}
impl Nested for Vector3 {
    fn to_row(&self) -> Row {
        Row::new().f64("x", self.x).f64("y", self.y).f64("z", self.z)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        Ok(Self { x: r.f64("x")?, y: r.f64("y")?, z: r.f64("z")? })
    }
}

/// `std/math/v1/Quaternion` (x, y, z, w).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quaternion {
    pub x: f64,
    pub y: f64,
    pub z: f64,
    pub w: f64,
}
impl Default for Quaternion {
    fn default() -> Self {
        Self { x: 0.0, y: 0.0, z: 0.0, w: 1.0 }
    }
}
impl Nested for Quaternion {
    fn to_row(&self) -> Row {
        Row::new().f64("x", self.x).f64("y", self.y).f64("z", self.z).f64("w", self.w)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        Ok(Self { x: r.f64("x")?, y: r.f64("y")?, z: r.f64("z")?, w: r.f64("w")? })
    }
}

/// `std/math/v1/Pose`.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Pose {
    pub position: Vector3,
    pub orientation: Quaternion,
}
impl Nested for Pose {
    fn to_row(&self) -> Row {
        Row::new().child("position", &self.position).child("orientation", &self.orientation)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        Ok(Self { position: r.child("position")?, orientation: r.child("orientation")? })
    }
}

/// `std/math/v1/Transform`.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Transform {
    pub translation: Vector3,
    pub rotation: Quaternion,
}
impl Nested for Transform {
    fn to_row(&self) -> Row {
        Row::new().child("translation", &self.translation).child("rotation", &self.rotation)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        Ok(Self { translation: r.child("translation")?, rotation: r.child("rotation")? })
    }
}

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

/// `std/vision/v1/BoundingBox`: top-left corner and size in pixels.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct BoundingBox {
    pub x: f32,
    pub y: f32,
    pub width: f32,
    pub height: f32,
    pub confidence: f32,
    pub label: String,
}
impl Nested for BoundingBox {
    fn to_row(&self) -> Row {
        Row::new().f32("x", self.x).f32("y", self.y).f32("width", self.width).f32("height", self.height).f32("confidence", self.confidence).str("label", &self.label)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        Ok(Self { x: r.f32("x")?, y: r.f32("y")?, width: r.f32("width")?, height: r.f32("height")?, confidence: r.f32("confidence")?, label: r.str("label")? })
    }
}

/// Detections on one frame (superset of `std/vision/v1/Detection`);
/// `class_ids[i]` is the model's class index of `boxes[i]`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Detections {
    pub boxes: Vec<BoundingBox>,
    pub class_ids: Vec<u32>,
    /// The frame the detector ran on; boxes are in its pixels.
    pub frame: FrameRef,
    pub image_width: u32,
    pub image_height: u32,
    /// Model name and version, so consumers can tell a swapped model.
    pub model: String,
}
impl Nested for Detections {
    fn to_row(&self) -> Row {
        Row::new()
            .children("boxes", &self.boxes)
            .u32s("class_ids", &self.class_ids)
            .child("frame", &self.frame)
            .u32("image_width", self.image_width)
            .u32("image_height", self.image_height)
            .str("model", &self.model)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        let d = Self {
            boxes: r.children("boxes")?,
            class_ids: r.u32s("class_ids")?,
            frame: r.child("frame")?,
            image_width: r.u32("image_width")?,
            image_height: r.u32("image_height")?,
            model: r.str("model")?,
        };
        if d.boxes.len() != d.class_ids.len() {
            return Err(SchemaError::Invalid { field: "class_ids".into(), reason: format!("{} class ids for {} boxes", d.class_ids.len(), d.boxes.len()) });
        }
        Ok(d)
    }
}
impl Message for Detections {
    const URN: &'static str = "eyerac/v1/Detections";
}

/// One datum of Pupil's online fixation detector, kept whole: the consumer
/// computes dwell over a run of one `id`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Fixation {
    pub id: u64,
    /// Window start, seconds, Pupil clock.
    pub timestamp: f64,
    pub host_timestamp: f64,
    /// Normalized position, origin bottom-left; may lie outside [0, 1].
    pub norm_x: f64,
    pub norm_y: f64,
    pub duration_ms: f64,
    pub dispersion_deg: f64,
    pub confidence: f64,
    pub method: String,
}
impl Nested for Fixation {
    fn to_row(&self) -> Row {
        Row::new()
            .u64("id", self.id)
            .f64("timestamp", self.timestamp)
            .f64("host_timestamp", self.host_timestamp)
            .f64("norm_x", self.norm_x)
            .f64("norm_y", self.norm_y)
            .f64("duration_ms", self.duration_ms)
            .f64("dispersion_deg", self.dispersion_deg)
            .f64("confidence", self.confidence)
            .str("method", &self.method)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        Ok(Self {
            id: r.u64("id")?,
            timestamp: r.f64("timestamp")?,
            host_timestamp: r.f64("host_timestamp")?,
            norm_x: r.f64("norm_x")?,
            norm_y: r.f64("norm_y")?,
            duration_ms: r.f64("duration_ms")?,
            dispersion_deg: r.f64("dispersion_deg")?,
            confidence: r.f64("confidence")?,
            method: r.str("method")?,
        })
    }
}
impl Message for Fixation {
    const URN: &'static str = "eyerac/v1/Fixation";
}

/// One gaze datum (only when the source is asked to subscribe to `gaze.`).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Gaze {
    pub topic: String,
    pub timestamp: f64,
    pub host_timestamp: f64,
    pub norm_x: f64,
    pub norm_y: f64,
    pub confidence: f64,
}
impl Nested for Gaze {
    fn to_row(&self) -> Row {
        Row::new()
            .str("topic", &self.topic)
            .f64("timestamp", self.timestamp)
            .f64("host_timestamp", self.host_timestamp)
            .f64("norm_x", self.norm_x)
            .f64("norm_y", self.norm_y)
            .f64("confidence", self.confidence)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        Ok(Self {
            topic: r.str("topic")?,
            timestamp: r.f64("timestamp")?,
            host_timestamp: r.f64("host_timestamp")?,
            norm_x: r.f64("norm_x")?,
            norm_y: r.f64("norm_y")?,
            confidence: r.f64("confidence")?,
        })
    }
}
impl Message for Gaze {
    const URN: &'static str = "eyerac/v1/Gaze";
}

/// A task selected by gaze: what to do, on which kind of object, and the
/// cutout of the user's view that shows the object.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Selection {
    pub selection_id: u64,
    pub task: String,
    /// Object class names the task accepts (from the task catalog).
    pub allowed_classes: Vec<String>,
    /// The pictogram's box in the source frame.
    pub pictogram: BoundingBox,
    /// The grown, clamped cutout; its `frame` is the source frame.
    pub cutout: Image,
    /// Top-left of the cutout in the source frame's pixels.
    pub cutout_x: u32,
    pub cutout_y: u32,
    pub fixation_id: u64,
    pub dwell_ms: f64,
    /// When the dwell was complete, host clock (Unix s): the end of the
    /// fixation run on the eye tracker's clock, moved to the host's with the
    /// fixation's own offset — where the user's wait for the robot starts.
    pub dwell_end_host: f64,
    /// Host clock (Unix s) after which no goal of this selection may start:
    /// when the gaze cursor gives up waiting and tells the user so.
    pub deadline_host: f64,
    /// Class names for the secondary object; empty when the task needs none.
    pub secondary_classes: Vec<String>,
    pub secondary_cutout: Option<Image>,
    /// Which build of the gaze cursor, loaded when, made it
    /// (`telemetry::producer`; empty in-process): a hot swap is visible
    /// in the data.
    pub producer: String,
}
impl Nested for Selection {
    fn to_row(&self) -> Row {
        Row::new()
            .u64("selection_id", self.selection_id)
            .str("task", &self.task)
            .strs("allowed_classes", &self.allowed_classes)
            .child("pictogram", &self.pictogram)
            .child("cutout", &self.cutout)
            .u32("cutout_x", self.cutout_x)
            .u32("cutout_y", self.cutout_y)
            .u64("fixation_id", self.fixation_id)
            .f64("dwell_ms", self.dwell_ms)
            .f64("dwell_end_host", self.dwell_end_host)
            .f64("deadline_host", self.deadline_host)
            .strs("secondary_classes", &self.secondary_classes)
            .opt_child("secondary_cutout", self.secondary_cutout.as_ref())
            .str("producer", &self.producer)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        Ok(Self {
            selection_id: r.u64("selection_id")?,
            task: r.str("task")?,
            allowed_classes: r.strs("allowed_classes")?,
            pictogram: r.child("pictogram")?,
            cutout: r.child("cutout")?,
            cutout_x: r.u32("cutout_x")?,
            cutout_y: r.u32("cutout_y")?,
            fixation_id: r.u64("fixation_id")?,
            dwell_ms: r.f64("dwell_ms")?,
            dwell_end_host: r.f64("dwell_end_host")?,
            deadline_host: r.f64("deadline_host")?,
            secondary_classes: r.strs("secondary_classes")?,
            secondary_cutout: r.opt_child("secondary_cutout")?,
            producer: r.str("producer")?,
        })
    }
}
impl Message for Selection {
    const URN: &'static str = "eyerac/v1/Selection";
}

/// How the matcher found (or failed to find) the object in the robot's view.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MatchMethod {
    Comparative,
    InTheWild,
}
impl MatchMethod {
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Comparative => "comparative",
            Self::InTheWild => "in-the-wild",
        }
    }
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "comparative" => Some(Self::Comparative),
            "in-the-wild" => Some(Self::InTheWild),
            _ => None,
        }
    }
}

/// Which object of a selection a match result is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ObjectRole {
    Primary,
    Secondary,
}
impl ObjectRole {
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Primary => "primary",
            Self::Secondary => "secondary",
        }
    }
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "primary" => Some(Self::Primary),
            "secondary" => Some(Self::Secondary),
            _ => None,
        }
    }
}

/// The matcher's decision for one object of one selection: a robot box, or an
/// explicit rejection with its reason. Never both.
#[derive(Debug, Clone, PartialEq)]
pub struct MatchResult {
    pub selection_id: u64,
    pub task: String,
    pub role: ObjectRole,
    pub method: Option<MatchMethod>,
    /// The matched box in the robot frame (with its class in `label`).
    pub object: Result<(BoundingBox, u32), String>,
    pub good_matches: u32,
    pub inliers: u32,
    pub score: f64,
    pub robot_frame: FrameRef,
    /// The selection's deadline (host clock, Unix s), carried on to the goal.
    pub deadline_host: f64,
    /// The object's pictogram card in the robot image (TL, TR, BR, BL
    /// pixels), where the matcher found it by its frame or its verified
    /// homography placed it: not the object's
    /// surface, so the localizer leaves its depth out.
    pub card: Option<[[f32; 2]; 4]>,
    /// Which build of the matcher, loaded when, decided (as `Selection::producer`).
    pub producer: String,
}
impl Default for MatchResult {
    fn default() -> Self {
        Self {
            selection_id: 0,
            task: String::new(),
            role: ObjectRole::Primary,
            method: None,
            object: Err(String::new()),
            good_matches: 0,
            inliers: 0,
            score: 0.0,
            robot_frame: FrameRef::default(),
            // Already past: a result nobody gave a deadline never moves the arm.
            deadline_host: 0.0,
            card: None,
            producer: String::new(),
        }
    }
}
impl Nested for MatchResult {
    fn to_row(&self) -> Row {
        let (accepted, object, class_id, rejection) = match &self.object {
            Ok((b, c)) => (true, Some(b), *c, ""),
            Err(reason) => (false, None, 0, reason.as_str()),
        };
        Row::new()
            .u64("selection_id", self.selection_id)
            .str("task", &self.task)
            .str("role", self.role.as_str())
            .str("method", self.method.map(MatchMethod::as_str).unwrap_or(""))
            .bool("accepted", accepted)
            .opt_child("object", object)
            .u32("class_id", class_id)
            .str("rejection", rejection)
            .u32("good_matches", self.good_matches)
            .u32("inliers", self.inliers)
            .f64("score", self.score)
            .child("robot_frame", &self.robot_frame)
            .f64("deadline_host", self.deadline_host)
            .f64s("card", &self.card.map_or_else(Vec::new, |q| q.iter().flatten().map(|&v| v as f64).collect()))
            .str("producer", &self.producer)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        let invalid = |field: &str, reason: String| SchemaError::Invalid { field: field.into(), reason };
        let role = r.str("role")?;
        let method = r.str("method")?;
        let accepted = r.bool("accepted")?;
        let object = match (accepted, r.opt_child::<BoundingBox>("object")?) {
            (true, Some(b)) => Ok((b, r.u32("class_id")?)),
            (false, None) => Err(r.str("rejection")?),
            (true, None) => return Err(invalid("object", "accepted without a box".into())),
            (false, Some(_)) => return Err(invalid("object", "rejected but carries a box".into())),
        };
        Ok(Self {
            selection_id: r.u64("selection_id")?,
            task: r.str("task")?,
            role: ObjectRole::parse(&role).ok_or_else(|| invalid("role", role.clone()))?,
            method: match method.as_str() {
                "" => None,
                m => Some(MatchMethod::parse(m).ok_or_else(|| invalid("method", m.into()))?),
            },
            object,
            good_matches: r.u32("good_matches")?,
            inliers: r.u32("inliers")?,
            score: r.f64("score")?,
            robot_frame: r.child("robot_frame")?,
            deadline_host: r.f64("deadline_host")?,
            card: match r.f64s("card")?.as_slice() {
                [] => None,
                v if v.len() == 8 && v.iter().all(|x| x.is_finite()) => Some([0, 1, 2, 3].map(|i| [v[2 * i] as f32, v[2 * i + 1] as f32])),
                v => return Err(invalid("card", format!("{} values, want 8 finite corner coordinates or none", v.len()))),
            },
            producer: r.str("producer")?,
        })
    }
}
impl Message for MatchResult {
    const URN: &'static str = "eyerac/v1/MatchResult";
}

/// Bytes of a `width`×`height` buffer of `bytes_per_item` each; None where
/// the product overflows (a peer's header claiming a huge size must give an
/// error, not a panic under `overflow-checks`).
pub fn buffer_len(width: u32, height: u32, bytes_per_item: usize) -> Option<usize> {
    (width as usize).checked_mul(height as usize)?.checked_mul(bytes_per_item)
}

/// `std/media/v1/PointCloud`: `points` is `width*height` xyz triplets of
/// little-endian f32, metres.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PointCloud {
    pub points: Buffer,
    pub width: u32,
    pub height: u32,
}
impl PointCloud {
    pub fn from_points(points: &[[f32; 3]]) -> Self {
        let bytes: Vec<u8> = points.iter().flatten().flat_map(|v| v.to_le_bytes()).collect();
        Self { points: Buffer::from_vec(bytes), width: points.len() as u32, height: 1 }
    }
    pub fn to_points(&self) -> Result<Vec<[f32; 3]>, SchemaError> {
        let n = buffer_len(self.width, self.height, 1).unwrap_or(usize::MAX);
        if buffer_len(self.width, self.height, 12) != Some(self.points.len()) {
            return Err(SchemaError::Invalid { field: "points".into(), reason: format!("{} bytes for {n} points", self.points.len()) });
        }
        Ok(self
            .points
            .chunks_exact(12)
            .map(|c| {
                let f = |i: usize| f32::from_le_bytes([c[i], c[i + 1], c[i + 2], c[i + 3]]);
                [f(0), f(4), f(8)]
            })
            .collect())
    }
}
impl Nested for PointCloud {
    fn to_row(&self) -> Row {
        Row::new().bytes("points", &self.points).u32("width", self.width).u32("height", self.height)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        Ok(Self { points: r.bytes("points")?, width: r.u32("width")?, height: r.u32("height")? })
    }
}

/// A task for the robot: where the object is in the robot base frame.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TaskGoal {
    pub goal_id: String,
    pub selection_id: u64,
    pub task: String,
    /// Name of the frame poses are in (the robot base).
    pub frame_id: String,
    pub target: Pose,
    /// Axis-aligned extent of the object's points, metres.
    pub extent: Vector3,
    pub points: PointCloud,
    /// For tasks with a second object (fill cup: the cup to pour into).
    pub secondary_target: Option<Pose>,
    pub timestamp: f64,
    /// Host clock (Unix s) after which the arm must refuse to start this
    /// goal: the user has been told by then that the selection is over.
    pub deadline_host: f64,
}
impl Nested for TaskGoal {
    fn to_row(&self) -> Row {
        Row::new()
            .str("goal_id", &self.goal_id)
            .u64("selection_id", self.selection_id)
            .str("task", &self.task)
            .str("frame_id", &self.frame_id)
            .child("target", &self.target)
            .child("extent", &self.extent)
            .child("points", &self.points)
            .opt_child("secondary_target", self.secondary_target.as_ref())
            .f64("timestamp", self.timestamp)
            .f64("deadline_host", self.deadline_host)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        Ok(Self {
            goal_id: r.str("goal_id")?,
            selection_id: r.u64("selection_id")?,
            task: r.str("task")?,
            frame_id: r.str("frame_id")?,
            target: r.child("target")?,
            extent: r.child("extent")?,
            points: r.child("points")?,
            secondary_target: r.opt_child("secondary_target")?,
            timestamp: r.f64("timestamp")?,
            deadline_host: r.f64("deadline_host")?,
        })
    }
}
impl Message for TaskGoal {
    const URN: &'static str = "eyerac/v1/TaskGoal";
}

/// The arm's state as its node reports it: the end-effector pose in the
/// base frame (the first link of the eye-in-hand chain; the hand-eye
/// calibration is the second).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ArmState {
    /// Name of the base frame.
    pub frame_id: String,
    /// End effector → base.
    pub ee_pose: Pose,
    /// A goal is executing (the camera may be moving).
    pub moving: bool,
    /// The goal the arm is executing (`selection-…`), empty when none: an
    /// arm that restarted and forgot its goal says so here, however fast
    /// it came back.
    pub goal_id: String,
    /// Host seconds of the reading.
    pub timestamp: f64,
}
impl Nested for ArmState {
    fn to_row(&self) -> Row {
        Row::new().str("frame_id", &self.frame_id).child("ee_pose", &self.ee_pose).bool("moving", self.moving).str("goal_id", &self.goal_id).f64("timestamp", self.timestamp)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        Ok(Self { frame_id: r.str("frame_id")?, ee_pose: r.child("ee_pose")?, moving: r.bool("moving")?, goal_id: r.str("goal_id")?, timestamp: r.f64("timestamp")? })
    }
}
impl Message for ArmState {
    const URN: &'static str = "eyerac/v1/ArmState";
}

/// Lifecycle of a task goal, as the robot node reports it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GoalState {
    Accepted,
    Executing,
    Succeeded,
    Aborted,
    Canceled,
}
impl GoalState {
    /// dora's `goal_status` vocabulary plus the two in-progress states.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Accepted => "accepted",
            Self::Executing => "executing",
            Self::Succeeded => "succeeded",
            Self::Aborted => "aborted",
            Self::Canceled => "canceled",
        }
    }
    pub fn parse(s: &str) -> Option<Self> {
        [Self::Accepted, Self::Executing, Self::Succeeded, Self::Aborted, Self::Canceled].into_iter().find(|g| g.as_str() == s)
    }
    pub fn is_terminal(self) -> bool {
        matches!(self, Self::Succeeded | Self::Aborted | Self::Canceled)
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct GoalStatus {
    pub goal_id: String,
    pub status: GoalState,
    pub message: String,
    pub timestamp: f64,
}
impl Default for GoalStatus {
    fn default() -> Self {
        Self { goal_id: String::new(), status: GoalState::Accepted, message: String::new(), timestamp: 0.0 }
    }
}
impl Nested for GoalStatus {
    fn to_row(&self) -> Row {
        Row::new().str("goal_id", &self.goal_id).str("status", self.status.as_str()).str("message", &self.message).f64("timestamp", self.timestamp)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        let status = r.str("status")?;
        Ok(Self {
            goal_id: r.str("goal_id")?,
            status: GoalState::parse(&status).ok_or_else(|| SchemaError::Invalid { field: "status".into(), reason: status })?,
            message: r.str("message")?,
            timestamp: r.f64("timestamp")?,
        })
    }
}
impl Message for GoalStatus {
    const URN: &'static str = "eyerac/v1/GoalStatus";
}

/// The goal id the localizer gives the goal of a selection, so the gaze
/// cursor can follow its status (one place for the convention).
pub fn goal_id_for(selection_id: u64) -> String {
    format!("selection-{selection_id}")
}

/// The goal id of a GoalCancel that cancels whatever goal runs: what a
/// stop look sends when the gaze cursor does not know what runs (after a
/// restart or hot swap, say). Every arm node honours it.
pub const CANCEL_ALL: &str = "*";

/// The selection a goal id was made for (see [`goal_id_for`]).
pub fn selection_of_goal(goal_id: &str) -> Option<u64> {
    goal_id.strip_prefix("selection-")?.parse().ok()
}

/// What the gaze cursor tells the user (a feedback node plays it).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CueKind {
    /// Dwell completed on a pictogram.
    Selected,
    /// Dwell completed on a pictogram under a rule that asks for a second
    /// act: the task is named, nothing is selected until the user confirms.
    Confirm,
    /// The secondary object (fill cup: the target cup) was taken.
    SecondarySelected,
    /// The robot accepted the goal.
    Sent,
    /// No object matched, or no answer: nothing was sent.
    Rejected,
    /// The stop pictogram cancelled the running goal.
    Cancelled,
    /// The robot finished (succeeded, aborted or canceled).
    RobotDone,
    /// Waited too long for the secondary object.
    Timeout,
    /// A part the user depends on failed: the eye tracker, the robot
    /// camera, the arm, a model (the text says which).
    Fault,
    /// That part works again.
    Recovered,
}
impl CueKind {
    pub const ALL: [CueKind; 10] = [Self::Selected, Self::Confirm, Self::SecondarySelected, Self::Sent, Self::Rejected, Self::Cancelled, Self::RobotDone, Self::Timeout, Self::Fault, Self::Recovered];
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Selected => "selected",
            Self::Confirm => "confirm",
            Self::SecondarySelected => "secondary-selected",
            Self::Sent => "sent",
            Self::Rejected => "rejected",
            Self::Cancelled => "cancelled",
            Self::RobotDone => "robot-done",
            Self::Timeout => "timeout",
            Self::Fault => "fault",
            Self::Recovered => "recovered",
        }
    }
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.as_str() == s)
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Cue {
    pub kind: CueKind,
    pub task: String,
    /// What to say ("drink", "no matching object, look again").
    pub text: String,
    pub selection_id: u64,
    /// Host seconds.
    pub timestamp: f64,
}
impl Default for Cue {
    fn default() -> Self {
        Self { kind: CueKind::Selected, task: String::new(), text: String::new(), selection_id: 0, timestamp: 0.0 }
    }
}
impl Nested for Cue {
    fn to_row(&self) -> Row {
        Row::new().str("kind", self.kind.as_str()).str("task", &self.task).str("text", &self.text).u64("selection_id", self.selection_id).f64("timestamp", self.timestamp)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        let kind = r.str("kind")?;
        Ok(Self {
            kind: CueKind::parse(&kind).ok_or_else(|| SchemaError::Invalid { field: "kind".into(), reason: kind })?,
            task: r.str("task")?,
            text: r.str("text")?,
            selection_id: r.u64("selection_id")?,
            timestamp: r.f64("timestamp")?,
        })
    }
}
impl Message for Cue {
    const URN: &'static str = "eyerac/v1/Cue";
}

#[derive(Debug, Clone, Default, PartialEq)]
pub struct GoalCancel {
    pub goal_id: String,
    pub reason: String,
    pub timestamp: f64,
}
impl Nested for GoalCancel {
    fn to_row(&self) -> Row {
        Row::new().str("goal_id", &self.goal_id).str("reason", &self.reason).f64("timestamp", self.timestamp)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        Ok(Self { goal_id: r.str("goal_id")?, reason: r.str("reason")?, timestamp: r.f64("timestamp")? })
    }
}
impl Message for GoalCancel {
    const URN: &'static str = "eyerac/v1/GoalCancel";
}

/// "The user's stop path is alive and goal `goal_id` may go on": the gaze
/// cursor sends one every tick while a goal of its own may run, and only
/// while it still sees world frames and the pictogram detector's answers
/// (the stop look works). An arm that hears none for its heartbeat timeout
/// halts the goal (docs/robot-interface.md): a dead-man rule, so a crashed
/// gaze cursor, Pupil source or detector stops the arm instead of leaving
/// it deaf to the stop look. [`CANCEL_ALL`] as the id covers any goal.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Heartbeat {
    pub goal_id: String,
    /// Host seconds when it was sent.
    pub timestamp: f64,
}
impl Nested for Heartbeat {
    fn to_row(&self) -> Row {
        Row::new().str("goal_id", &self.goal_id).f64("timestamp", self.timestamp)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        Ok(Self { goal_id: r.str("goal_id")?, timestamp: r.f64("timestamp")? })
    }
}
impl Message for Heartbeat {
    const URN: &'static str = "eyerac/v1/Heartbeat";
}

/// The messages that are decisions, not samples: a look, its match, a goal,
/// its status, a cancel, a cue. Losing one loses a command, a stop or the
/// user's feedback, so every dataflow edge carrying one declares
/// `queue_policy: backpressure` — which also keeps it on dora's lossless
/// daemon path instead of direct zenoh, which drops messages under load.
/// Images, depth and gaze are samples: the next one replaces a lost one.
/// (`tests/dataflow_edges.rs` checks every dataflow in the repository.)
pub const DECISION_URNS: [&str; 6] = [Selection::URN, MatchResult::URN, TaskGoal::URN, GoalStatus::URN, GoalCancel::URN, Cue::URN];

#[cfg(test)]
mod tests;

#[cfg(test)]
mod fuzz_tests;
