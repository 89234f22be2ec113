//! Pinhole cameras posed in the world (robot base) frame. Camera axes follow
//! OpenCV and librealsense: x right, y down, z forward. Pixel `i` spans
//! `[i, i+1)`, so its centre is `i + 0.5` and boxes are `[x, x+width)`.

use nalgebra as na;

use eyerac::schema::Intrinsics;

pub type Iso = na::Isometry3<f64>;
pub type P3 = na::Point3<f64>;
pub type V3 = na::Vector3<f64>;

#[derive(Debug, Clone)]
pub struct Camera {
    pub intrinsics: Intrinsics,
    /// Camera → world.
    pub pose: Iso,
}

impl Camera {
    pub fn new(intrinsics: Intrinsics, pose: Iso) -> Self {
        Self { intrinsics, pose }
    }

    /// The same camera with its image scaled by `k` (a cheaper render of
    /// the same view).
    pub fn scaled(&self, k: f64) -> Self {
        let mut c = self.clone();
        let i = &mut c.intrinsics;
        i.width = (i.width as f64 * k).round() as u32;
        i.height = (i.height as f64 * k).round() as u32;
        (i.fx, i.fy, i.ppx, i.ppy) = (i.fx * k, i.fy * k, i.ppx * k, i.ppy * k);
        c
    }

    /// World-frame ray direction through image point (u, v), scaled so that
    /// its camera-frame z is 1: a hit at parameter t lies at depth z = t.
    pub fn ray(&self, u: f64, v: f64) -> V3 {
        let k = &self.intrinsics;
        self.pose.rotation * V3::new((u - k.ppx) / k.fx, (v - k.ppy) / k.fy, 1.0)
    }

    /// [`Self::ray`] for many pixels: ray(u, v) = base + u·du + v·dv.
    pub fn ray_basis(&self) -> (V3, V3, V3) {
        let k = &self.intrinsics;
        let r = self.pose.rotation.to_rotation_matrix();
        let m = r.matrix();
        (m * V3::new(-k.ppx / k.fx, -k.ppy / k.fy, 1.0), m.column(0) / k.fx, m.column(1) / k.fy)
    }

    pub fn origin(&self) -> P3 {
        P3::from(self.pose.translation.vector)
    }

    /// Image point of a world point, or None when it is behind the camera.
    pub fn project(&self, p: &P3) -> Option<[f64; 2]> {
        let c = self.pose.inverse_transform_point(p);
        if c.z <= 1e-6 {
            return None;
        }
        let k = &self.intrinsics;
        Some([k.fx * c.x / c.z + k.ppx, k.fy * c.y / c.z + k.ppy])
    }

    /// Depth (camera z) of a world point.
    pub fn depth_of(&self, p: &P3) -> f64 {
        self.pose.inverse_transform_point(p).z
    }
}

/// Camera → world pose of a camera at `eye` looking at `target`, world z up.
pub fn look_at(eye: P3, target: P3) -> Iso {
    let f = (target - eye).normalize();
    // Straight up or down: pick any horizontal right vector.
    let up = if f.cross(&V3::z()).norm() < 1e-6 { V3::x() } else { V3::z() };
    let x = f.cross(&up).normalize();
    let y = f.cross(&x);
    let r = na::Rotation3::from_matrix_unchecked(na::Matrix3::from_columns(&[x, y, f]));
    Iso::from_parts(na::Translation3::from(eye.coords), na::UnitQuaternion::from_rotation_matrix(&r))
}

pub use eyerac::transforms::pose_from;

/// The shared schema's pose of an isometry.
pub fn to_schema_pose(p: &Iso) -> eyerac::schema::Pose {
    let q = p.rotation.quaternion();
    eyerac::schema::Pose {
        position: eyerac::schema::Vector3 { x: p.translation.x, y: p.translation.y, z: p.translation.z },
        orientation: eyerac::schema::Quaternion { x: q.i, y: q.j, z: q.k, w: q.w },
    }
}

/// The shared schema's transform of an isometry.
pub fn to_schema_transform(p: &Iso) -> eyerac::schema::Transform {
    let pose = to_schema_pose(p);
    eyerac::schema::Transform { translation: pose.position, rotation: pose.orientation }
}
