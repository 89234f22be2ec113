//! Rigid transforms as settings write them. A transform named `a_from_b`
//! maps coordinates in frame b to frame a.

use nalgebra as na;

pub type Iso = na::Isometry3<f64>;

/// The transform of a translation (m) and roll/pitch/yaw (degrees, about
/// x, y, z, applied z·y·x): what a calibration or a scenario writes.
pub fn pose_from(translation: [f64; 3], rpy_deg: [f64; 3]) -> Iso {
    let [r, p, y] = rpy_deg.map(f64::to_radians);
    Iso::from_parts(na::Translation3::new(translation[0], translation[1], translation[2]), na::UnitQuaternion::from_euler_angles(r, p, y))
}

/// A pose setting that is not six finite numbers.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("expected six finite numbers x,y,z,roll,pitch,yaw (metres; degrees about x, y, z)")]
pub struct Pose6Error;

/// `x,y,z,roll,pitch,yaw` → pose (metres; degrees about x, y, z).
pub fn parse_pose6(s: &str) -> Result<Iso, Pose6Error> {
    let v: Vec<f64> = s.split(',').map(|p| p.trim().parse::<f64>()).collect::<Result<_, _>>().map_err(|_| Pose6Error)?;
    match v.as_slice() {
        [x, y, z, r, p, yw] if v.iter().all(|a| a.is_finite()) => Ok(pose_from([*x, *y, *z], [*r, *p, *yw])),
        _ => Err(Pose6Error),
    }
}

/// Pose → `x,y,z,roll,pitch,yaw` (metres; degrees about x, y, z, as
/// [`pose_from`] takes them), to 0.1 mm and 0.001°: a setting's text.
pub fn format_pose6(p: &Iso) -> String {
    let t = p.translation.vector;
    let (r, pitch, y) = p.rotation.euler_angles();
    format!("{:.4},{:.4},{:.4},{:.3},{:.3},{:.3}", t.x, t.y, t.z, r.to_degrees(), pitch.to_degrees(), y.to_degrees())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_formatted_pose_parses_back_to_itself() {
        let p = pose_from([0.01, -0.032, 0.058], [12.5, -40.0, -90.0]);
        let q = parse_pose6(&format_pose6(&p)).unwrap();
        assert!((p.inverse() * q).translation.vector.norm() < 1e-4 && (p.inverse() * q).rotation.angle() < 1e-4, "{}", format_pose6(&p));
    }

    #[test]
    fn a_pose_from_translation_and_yaw_maps_a_known_point() {
        // Yaw 90°: the child's x axis is the parent's y; then shifted.
        let parent_from_child = pose_from([1.0, 2.0, 3.0], [0.0, 0.0, 90.0]);
        let p = parent_from_child * na::Point3::new(1.0, 0.0, 0.0);
        assert!((p - na::Point3::new(1.0, 3.0, 3.0)).norm() < 1e-12, "{p}");
    }
}
