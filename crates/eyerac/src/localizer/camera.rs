//! The RGB-D camera's geometry from its `CameraInfo`, and the rigid
//! transforms of the schema's poses (`a_from_b` maps b's coordinates into a).

use super::*;

/// The RGB-D camera's geometry from its `CameraInfo`.
#[derive(Debug, Clone, PartialEq)]
pub struct RgbdGeometry {
    pub color: Lens,
    pub depth: Lens,
    /// Depth camera frame → colour camera frame.
    pub color_from_depth: Iso,
    pub depth_scale: f64,
}

pub fn iso_of_pose(p: &Pose) -> Result<Iso, GeometryError> {
    iso_of(&p.position, &p.orientation)
}

pub fn iso_of_transform(t: &Transform) -> Result<Iso, GeometryError> {
    iso_of(&t.translation, &t.rotation)
}

pub(super) fn iso_of(t: &Vector3, q: &Quaternion) -> Result<Iso, GeometryError> {
    let v = [t.x, t.y, t.z, q.x, q.y, q.z, q.w];
    if !v.iter().all(|x| x.is_finite()) {
        return Err(GeometryError::PoseNotFinite);
    }
    let q = na::Quaternion::new(q.w, q.x, q.y, q.z);
    let n = q.norm();
    // A unit quaternion sent as f64 is within 1e-6 of norm 1; anything
    // further off is a wrong message, not rounding.
    if (n - 1.0).abs() > 1e-3 {
        return Err(GeometryError::NotARotation(n));
    }
    Ok(Iso::from_parts(na::Translation3::new(t.x, t.y, t.z), na::UnitQuaternion::new_normalize(q)))
}

pub fn pose_of_iso(p: &Iso) -> Pose {
    let q = p.rotation.quaternion();
    Pose { position: Vector3 { x: p.translation.x, y: p.translation.y, z: p.translation.z }, orientation: Quaternion { x: q.i, y: q.j, z: q.k, w: q.w } }
}

impl RgbdGeometry {
    pub fn from_camera_info(c: &CameraInfo) -> Result<Self, GeometryError> {
        let scale = c.depth_scale as f64;
        if !(scale.is_finite() && scale > 0.0) {
            return Err(GeometryError::DepthScale(scale));
        }
        Ok(Self {
            color: Lens::new(&c.color).map_err(GeometryError::in_part("colour"))?,
            depth: Lens::new(&c.depth).map_err(GeometryError::in_part("depth"))?,
            color_from_depth: iso_of_transform(&c.color_from_depth).map_err(GeometryError::in_part("color_from_depth"))?,
            depth_scale: scale,
        })
    }

    pub fn color_intrinsics(&self) -> &Intrinsics {
        &self.color.intrinsics
    }
}
