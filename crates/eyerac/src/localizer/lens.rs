//! Pixel ↔ ray for one camera stream, with the distortion models a
//! RealSense reports (librealsense's names and conventions).

use nalgebra as na;

use crate::schema::Intrinsics;

pub type V3 = na::Vector3<f64>;

#[derive(Debug, Clone, Copy, PartialEq)]
enum Distortion {
    None,
    /// Coefficients map undistorted → distorted; deprojection iterates.
    BrownConrady([f64; 5]),
    /// Coefficients map distorted → undistorted: deprojection applies them
    /// directly, projection iterates (librealsense's colour streams).
    InverseBrownConrady([f64; 5]),
}

/// A camera model a peer sent that no pixel can be mapped through.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GeometryError {
    #[error("intrinsics {width}x{height} fx {fx} fy {fy}: not a camera")]
    NotACamera { width: u32, height: u32, fx: f64, fy: f64 },
    #[error("distortion {model:?} needs 5 coefficients, got {got}")]
    CoefficientCount { model: String, got: usize },
    #[error("distortion {0:?}: coefficients not finite")]
    CoefficientsNotFinite(String),
    #[error("distortion model {0:?} is not supported (none, brown_conrady, modified_brown_conrady, inverse_brown_conrady)")]
    UnsupportedModel(String),
    #[error("pose has non-finite values")]
    PoseNotFinite,
    #[error("rotation quaternion has norm {0:.4}, not 1")]
    NotARotation(f64),
    #[error("camera_info: depth_scale {0} is not positive")]
    DepthScale(f64),
    /// Which part of a `CameraInfo` was wrong.
    #[error("camera_info {part}: {error}")]
    In { part: &'static str, error: Box<GeometryError> },
}

impl GeometryError {
    pub(super) fn in_part(part: &'static str) -> impl Fn(Self) -> Self {
        move |e| Self::In { part, error: Box::new(e) }
    }
}

/// One stream's intrinsics, checked once.
#[derive(Debug, Clone, PartialEq)]
pub struct Lens {
    pub intrinsics: Intrinsics,
    distortion: Distortion,
}

/// Fixed-point iterations for inverting a Brown–Conrady polynomial (what
/// librealsense does; converges well within the field of view).
const INVERT_ITERATIONS: usize = 10;

fn brown(c: &[f64; 5], x: f64, y: f64) -> (f64, f64) {
    let r2 = x * x + y * y;
    let f = 1.0 + c[0] * r2 + c[1] * r2 * r2 + c[4] * r2 * r2 * r2;
    (x * f + 2.0 * c[2] * x * y + c[3] * (r2 + 2.0 * x * x), y * f + 2.0 * c[3] * x * y + c[2] * (r2 + 2.0 * y * y))
}

/// Solves brown(c, x, y) = (xd, yd) for (x, y).
fn invert_brown(c: &[f64; 5], xd: f64, yd: f64) -> (f64, f64) {
    let (mut x, mut y) = (xd, yd);
    for _ in 0..INVERT_ITERATIONS {
        let (bx, by) = brown(c, x, y);
        x -= bx - xd;
        y -= by - yd;
    }
    (x, y)
}

impl Lens {
    pub fn new(k: &Intrinsics) -> Result<Self, GeometryError> {
        let finite = [k.fx, k.fy, k.ppx, k.ppy].iter().all(|v| v.is_finite());
        if !(finite && k.fx > 0.0 && k.fy > 0.0 && k.width > 0 && k.height > 0) {
            return Err(GeometryError::NotACamera { width: k.width, height: k.height, fx: k.fx, fy: k.fy });
        }
        let coeffs = || -> Result<[f64; 5], GeometryError> {
            let c: [f64; 5] = k.coeffs.as_slice().try_into().map_err(|_| GeometryError::CoefficientCount { model: k.model.clone(), got: k.coeffs.len() })?;
            if c.iter().all(|v| v.is_finite()) { Ok(c) } else { Err(GeometryError::CoefficientsNotFinite(k.model.clone())) }
        };
        let distortion = match k.model.as_str() {
            "none" | "" => Distortion::None,
            // D4xx depth streams report brown_conrady with zero coefficients.
            "brown_conrady" | "modified_brown_conrady" => match coeffs()? {
                c if c == [0.0; 5] => Distortion::None,
                c => Distortion::BrownConrady(c),
            },
            "inverse_brown_conrady" => match coeffs()? {
                c if c == [0.0; 5] => Distortion::None,
                c => Distortion::InverseBrownConrady(c),
            },
            other => return Err(GeometryError::UnsupportedModel(other.to_string())),
        };
        Ok(Self { intrinsics: k.clone(), distortion })
    }

    /// The camera-frame point at depth `z` (metres, along the optical axis)
    /// seen at pixel coordinates (u, v); a pixel's centre is (i + 0.5, j + 0.5).
    pub fn deproject(&self, u: f64, v: f64, z: f64) -> V3 {
        let k = &self.intrinsics;
        let (xd, yd) = ((u - k.ppx) / k.fx, (v - k.ppy) / k.fy);
        let (x, y) = match &self.distortion {
            Distortion::None => (xd, yd),
            Distortion::BrownConrady(c) => invert_brown(c, xd, yd),
            Distortion::InverseBrownConrady(c) => brown(c, xd, yd),
        };
        V3::new(x * z, y * z, z)
    }

    /// Pixel coordinates of a camera-frame point; `None` behind the camera.
    pub fn project(&self, p: &V3) -> Option<[f64; 2]> {
        if p.z <= 1e-9 {
            return None;
        }
        let k = &self.intrinsics;
        let (x, y) = (p.x / p.z, p.y / p.z);
        let (xd, yd) = match &self.distortion {
            Distortion::None => (x, y),
            Distortion::BrownConrady(c) => brown(c, x, y),
            Distortion::InverseBrownConrady(c) => invert_brown(c, x, y),
        };
        Some([xd * k.fx + k.ppx, yd * k.fy + k.ppy])
    }

    pub fn contains(&self, px: [f64; 2]) -> bool {
        px[0] >= 0.0 && px[1] >= 0.0 && px[0] < self.intrinsics.width as f64 && px[1] < self.intrinsics.height as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::schema::Intrinsics;

    #[test]
    fn lens_round_trips_with_each_distortion_model() {
        let k = |model: &str, coeffs: Vec<f64>| Intrinsics { width: 640, height: 480, fx: 386.0, fy: 385.0, ppx: 321.0, ppy: 239.0, model: model.into(), coeffs };
        let c = vec![0.08, -0.05, 0.001, -0.0015, 0.01];
        for (model, coeffs) in [("none", vec![0.0; 5]), ("brown_conrady", c.clone()), ("inverse_brown_conrady", c.clone()), ("modified_brown_conrady", c)] {
            let lens = Lens::new(&k(model, coeffs)).unwrap();
            for (u, v) in [(10.5, 10.5), (320.5, 240.5), (600.5, 450.5)] {
                let p = lens.deproject(u, v, 0.8);
                assert!((p.z - 0.8).abs() < 1e-12);
                let q = lens.project(&p).unwrap();
                assert!((q[0] - u).abs() < 1e-3 && (q[1] - v).abs() < 1e-3, "{model}: ({u}, {v}) → {q:?}");
            }
        }
        assert_eq!(Lens::new(&k("kannala_brandt4", vec![0.0; 4])).unwrap_err(), GeometryError::UnsupportedModel("kannala_brandt4".into()));
        assert!(Lens::new(&k("brown_conrady", vec![0.1; 3])).unwrap_err().to_string().contains("5 coefficients"));
        assert!(matches!(Lens::new(&Intrinsics { fx: 0.0, ..k("none", vec![]) }), Err(GeometryError::NotACamera { .. })));
    }
}
