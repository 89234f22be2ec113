//! Planes: the support under the object and the background behind it,
//! fitted by RANSAC (MSAC scoring) and refined by least squares.

use super::*;

/// A plane n·p + d = 0, n pointing to the camera's side.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plane {
    pub normal: V3,
    pub d: f64,
}

impl Plane {
    pub fn distance(&self, p: &V3) -> f64 {
        self.normal.dot(p) + self.d
    }
    pub(super) fn transformed(&self, t: &Iso) -> Plane {
        let n = t.rotation * self.normal;
        let p0 = t * P3::from(-self.normal * self.d);
        Plane { normal: n, d: -n.dot(&p0.coords) }
    }
}

/// RANSAC plane through the ring's points (seeded), refined by least squares;
/// `None` when it explains fewer than `min_count`. Also the RMS residual.
/// `upright`: only planes whose normal is within the angle (its cosine) of
/// this direction. Hypotheses are scored MSAC-style (truncated squared
/// residuals), not by inlier count: a plane tilted to take a strip of a
/// wall beside the table would otherwise outnumber the table itself.
pub fn fit_plane(ring: &[V3], min_count: usize, upright: Option<(V3, f64)>, cfg: &LocalizerConfig) -> Option<(Plane, f64)> {
    const MIN_RING: usize = 30;
    // Hypotheses are scored on at most this many points, evenly spread.
    const SCORED: usize = 3000;
    // The three points of a hypothesis lie within this of each other: a
    // plane is sampled where it is, not across the gap between two.
    const SPAN_M: f64 = 0.15;
    if ring.len() < MIN_RING.max(min_count) {
        return None;
    }
    let scored: Vec<V3> = ring.iter().step_by(ring.len().div_ceil(SCORED)).copied().collect();
    let t2 = cfg.plane_inlier_m * cfg.plane_inlier_m;
    let mut rng = ChaCha8Rng::seed_from_u64(cfg.seed);
    let mut best: Option<(f64, Plane)> = None;
    let (mut tried, mut drawn) = (0, 0);
    while tried < cfg.ransac_iterations && drawn < 50 * cfg.ransac_iterations {
        drawn += 1;
        let [a, b, c] = [0, 1, 2].map(|_| ring[rng.random_range(0..ring.len())]);
        if (b - a).norm() > SPAN_M || (c - a).norm() > SPAN_M {
            continue;
        }
        let Some(n) = (b - a).cross(&(c - a)).try_normalize(1e-9) else { continue };
        if upright.is_some_and(|(up, cos)| n.dot(&up).abs() < cos) {
            continue;
        }
        tried += 1;
        let pl = Plane { normal: n, d: -n.dot(&a) };
        let cost: f64 = scored.iter().map(|p| pl.distance(p).powi(2).min(t2)).sum();
        if best.is_none_or(|(k, _)| cost < k) {
            best = Some((cost, pl));
        }
    }
    let (_, rough) = best?;
    let near = |pl: &Plane, band: f64| -> Vec<V3> { ring.iter().copied().filter(|p| pl.distance(p).abs() < band).collect() };
    if near(&rough, cfg.plane_inlier_m).len() < min_count.max(3) {
        return None;
    }
    // Least squares on narrowing bands: what else lies within the first
    // band (the top rows of a wall below the table's edge) tilts the plane.
    let mut plane = rough;
    for band in [1.0, 0.5, 0.25].map(|k| k * cfg.plane_inlier_m) {
        let inliers = near(&plane, band);
        if inliers.len() < 3 {
            break;
        }
        let mean = inliers.iter().sum::<V3>() / inliers.len() as f64;
        let cov = inliers.iter().fold(na::Matrix3::zeros(), |m, p| m + (p - mean) * (p - mean).transpose());
        let eig = na::SymmetricEigen::new(cov);
        let mut n: V3 = eig.eigenvectors.column(eig.eigenvalues.imin()).into_owned();
        // Face the camera (the colour frame's origin).
        if n.dot(&(-mean)) < 0.0 {
            n = -n;
        }
        plane = Plane { normal: n, d: -n.dot(&mean) };
    }
    let inliers = near(&plane, cfg.plane_inlier_m);
    if inliers.is_empty() {
        return None;
    }
    let rms = (inliers.iter().map(|p| plane.distance(p).powi(2)).sum::<f64>() / inliers.len() as f64).sqrt();
    Some((plane, rms))
}
