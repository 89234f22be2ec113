//! Frames and the images they name: the reference every image, detection
//! list, selection and match carries, colour and depth images.

use super::*;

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

/// Bytes of a `width`×`height` buffer of `bytes_per_item` each; None where
/// the product overflows (a peer's header claiming a huge size must give an
/// error, not a panic under `overflow-checks`).
pub fn buffer_len(width: u32, height: u32, bytes_per_item: usize) -> Option<usize> {
    (width as usize).checked_mul(height as usize)?.checked_mul(bytes_per_item)
}
