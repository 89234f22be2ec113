//! Geometry the messages share (dora's std/math types): vectors,
//! quaternions, poses, transforms, point clouds.

use super::*;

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
