//! The localizer: where, in the robot base frame, is the object in a matched
//! box of the robot's colour image?
//!
//! Paper eq. 3–6, made robust: every valid depth pixel is deprojected with
//! the depth intrinsics, moved into the colour camera's frame with the
//! depth→colour extrinsics and reprojected with the colour intrinsics; the
//! points landing in the box are the candidates. Then, beyond the paper:
//!
//! 1. **coverage checks** — the box must lie in the depth camera's field of
//!    view and hold enough valid depth, or the result is an explicit
//!    failure (never a goal from a handful of pixels);
//! 2. **support plane** — RANSAC planes through the points in a ring around
//!    the box, the support (a near-horizontal one: the table) first, then a
//!    wall behind, remove the background inside the box;
//! 3. **surface segmentation** — connected components on the depth grid
//!    (neighbours closer than a depth jump); the component covering the
//!    box's centre is the object, so a nearer or farther neighbour poking
//!    into the box is cut off;
//! 4. **centre** — the visible surface's centroid lies in front of the
//!    object's centre (a cup of radius r: ≈0.8 r). Objects standing on a
//!    support plane get a model-based centre: half their height above the
//!    plane (refused when their surface stops short of the box's top in a
//!    depth hole: the height is not measured), and horizontally the middle
//!    of its top face where the camera sees it whole (looking down at a
//!    table), else the centre of a circle fitted to the sides (cylinders)
//!    or the midpoint of the two outermost edges (boxes seen corner-on). Without a support plane the centroid is
//!    the target.
//!
//! Pure library: no clock, no I/O. [`service`] pairs match results with
//! depth frames and camera poses; `nodes/localizer` is its dora adapter.

mod camera;
mod centre;
mod config;
pub mod lens;
mod plane;
mod region;
pub mod service;
mod surface;

use nalgebra as na;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::schema::{BoundingBox, CameraInfo, DepthImage, Intrinsics, Pose, Quaternion, Transform, Vector3};
pub use camera::{RgbdGeometry, iso_of_pose, iso_of_transform, pose_of_iso};
use centre::*;
pub use config::LocalizerConfig;
pub use lens::{GeometryError, Lens};
pub use plane::{Plane, fit_plane};
use region::*;
use surface::*;

pub type Iso = na::Isometry3<f64>;
pub type V3 = na::Vector3<f64>;
pub type P3 = na::Point3<f64>;

/// Why no position could be given. Each is a reason to send nothing.
#[derive(Debug, Clone, PartialEq)]
pub enum LocalizeError {
    BadBox(String),
    SizeMismatch(String),
    /// Share of the box outside the depth camera's field of view.
    OutsideDepthFov(f64),
    NoDepth,
    /// Share of the box with valid depth.
    DepthHoles(f64),
    /// Points left on the object's surface, and how many were needed.
    TooFewPoints {
        found: usize,
        needed: usize,
    },
    /// The object's surface ends this share of the box below its top (1:
    /// the box's top is the image's border).
    TopNotMeasured(f64),
    /// No table (near-horizontal plane) around the box: the visible
    /// surface's centroid is all there is, centimetres in front of the
    /// object's centre (p50 34 mm on the benchmark).
    NoSupport,
}

impl std::fmt::Display for LocalizeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::BadBox(m) => write!(f, "bad box: {m}"),
            Self::SizeMismatch(m) => write!(f, "frame size mismatch: {m}"),
            Self::OutsideDepthFov(s) => write!(f, "{:.0}% of the box is outside the depth camera's view", s * 100.0),
            Self::NoDepth => write!(f, "no valid depth in the box"),
            Self::DepthHoles(c) => write!(f, "depth holes: only {:.0}% of the box has depth", c * 100.0),
            Self::TooFewPoints { found, needed } => write!(f, "{found} object points after background removal, {needed} needed"),
            Self::TopNotMeasured(g) if *g >= 1.0 => write!(f, "top not measured: the box ends at the image's border on its upper side"),
            Self::TopNotMeasured(g) => write!(f, "top not measured: the object's depth ends {:.0}% of the box below its top (too near for the depth camera, or hidden)", g * 100.0),
            Self::NoSupport => write!(f, "no table found around the box: only the visible surface was measured, not the object's centre"),
        }
    }
}

/// How the target position was obtained.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CentreMethod {
    /// Upright on a support plane, top face in view: its middle.
    TopFace,
    /// Upright on a support plane, circle fitted to the surface.
    Cylinder,
    /// Upright on a support plane, midpoint of the outermost edges.
    Prism,
    /// Flat on a support plane: the box centre's ray on the plane.
    Flat,
}

impl CentreMethod {
    pub fn as_str(self) -> &'static str {
        match self {
            Self::TopFace => "top-face",
            Self::Cylinder => "cylinder",
            Self::Prism => "prism",
            Self::Flat => "flat",
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Localization {
    /// Target in the base frame: position of the object's centre; for
    /// objects on a support plane, z along the plane's normal (up) and x the
    /// horizontal viewing direction (the approach), else identity.
    pub target: Iso,
    pub method: CentreMethod,
    /// Centroid of the visible surface points, base frame.
    pub centroid: P3,
    /// Axis-aligned size of the object points (2nd–98th percentile), base frame.
    pub extent: V3,
    /// The object's surface points, base frame.
    pub points: Vec<P3>,
    /// The support plane in the base frame, if one was found.
    pub support: Option<Plane>,
    /// Share of the box with valid depth.
    pub depth_coverage: f64,
    /// Candidate points in the box, and how many the background removal dropped.
    pub candidates: usize,
    pub background: usize,
    /// Depth points on the pictogram card, left out.
    pub card_points: usize,
    /// Share of the chosen surface's points that lie in the ring around the
    /// box, not in it: a diagnostic (`eyerac-localize bench` prints it); no
    /// bound on it tells an occluder from the object (docs/localizer.md).
    pub spill: f64,
    /// How high the surface rises over its upright support (its 98th
    /// percentile), metres; None without one.
    pub height_m: Option<f64>,
    /// Where the centre is the top face's middle: the face's depth along
    /// the view over its width across it, on the support. A round top seen
    /// whole measures about 1; seen at a grazing angle, or partly hidden,
    /// far from it (the catalog's `round_top` check).
    pub top_aspect: Option<f64>,
}

impl Localization {
    /// What the catalog holds against the object's class.
    pub fn measured(&self) -> crate::catalog::Measured {
        crate::catalog::Measured { largest_m: self.extent.max(), height_m: self.height_m, top_aspect: self.top_aspect }
    }
}

/// Locates the object in `bbox` (colour pixels) using `depth`;
/// `base_from_camera` is the colour camera's pose in the base frame. `card`:
/// where the object's pictogram card is in the colour image (the matcher's
/// homography), if known — a card stands in front of its object and, on a
/// flat one (a plate, a spoon), would count as most of its height.
pub fn localize(geom: &RgbdGeometry, depth: &DepthImage, bbox: &BoundingBox, card: Option<&[[f32; 2]; 4]>, base_from_camera: &Iso, cfg: &LocalizerConfig) -> Result<Localization, LocalizeError> {
    let ck = &geom.color.intrinsics;
    let dk = &geom.depth.intrinsics;
    if depth.width != dk.width || depth.height != dk.height {
        return Err(LocalizeError::SizeMismatch(format!("depth frame {}x{}, depth intrinsics {}x{}", depth.width, depth.height, dk.width, dk.height)));
    }
    depth.validate().map_err(|e| LocalizeError::SizeMismatch(e.to_string()))?;
    let (cw, ch) = (ck.width as f64, ck.height as f64);
    let vals = [bbox.x, bbox.y, bbox.width, bbox.height];
    if !vals.iter().all(|v| v.is_finite()) || bbox.width < 2.0 || bbox.height < 2.0 {
        return Err(LocalizeError::BadBox(format!("{:?} is not a box of at least 2×2 px", vals)));
    }
    let full = Rect { x0: (bbox.x as f64).max(0.0), y0: (bbox.y as f64).max(0.0), x1: ((bbox.x + bbox.width) as f64).min(cw), y1: ((bbox.y + bbox.height) as f64).min(ch) };
    if full.area() < 4.0 {
        return Err(LocalizeError::BadBox(format!("{:?} lies outside the {}x{} colour image", vals, ck.width, ck.height)));
    }
    let inner = full.grown(-cfg.box_margin, cw, ch);
    let outer = full.grown(cfg.ring, cw, ch);
    let card = card.and_then(|q| Quad::grown(q, cfg.card_margin));

    // Paper eq. 3–6: depth pixel → depth frame → colour frame → colour pixel.
    let scale = geom.depth_scale;
    let mut in_box = Vec::new();
    let mut ring = Vec::new();
    let mut card_px = Vec::new();
    for row in 0..depth.height {
        for col in 0..depth.width {
            let raw = depth.raw_at(col, row).unwrap_or(0);
            if raw == 0 {
                continue;
            }
            let z = raw as f64 * scale;
            if z < cfg.min_depth_m || z > cfg.max_depth_m {
                continue;
            }
            let p = geom.color_from_depth * P3::from(geom.depth.deproject(col as f64 + 0.5, row as f64 + 0.5, z));
            let Some(px) = geom.color.project(&p.coords) else { continue };
            if !outer.contains(px) {
                continue;
            }
            if card.is_some_and(|q| q.contains(px)) {
                if inner.contains(px) {
                    card_px.push(px);
                }
                continue;
            }
            let s = Sample { col, row, p: p.coords, px };
            if inner.contains(px) {
                in_box.push(s);
            } else if !full.contains(px) {
                ring.push(s);
            }
        }
    }

    // Coverage: how much of the box the depth camera sees, and with depth.
    let z_ref = median(in_box.iter().map(|s| s.p.z).collect()).unwrap_or(1.0);
    let in_fov = fov_share(geom, &inner, z_ref);
    if 1.0 - in_fov > cfg.max_outside_fov {
        return Err(LocalizeError::OutsideDepthFov(1.0 - in_fov));
    }
    if in_box.is_empty() {
        return Err(LocalizeError::NoDepth);
    }
    // Depth pixels per colour pixel (same depth; parallax ignored).
    let density = (dk.fx * dk.fy) / (ck.fx * ck.fy);
    let expected = inner.area() * in_fov * density;
    // The card's points had depth: they count as covered.
    let card_points = card_px.len();
    let coverage = ((in_box.len() + card_points) as f64 / expected.max(1.0)).min(1.0);
    if coverage < cfg.min_depth_coverage {
        return Err(LocalizeError::DepthHoles(coverage));
    }

    // Background: the support (the table the object stands on) and one
    // more plane in what is left (a wall behind, the table behind a wall).
    // The support is sought first and among near-horizontal planes only:
    // near a table's far edge the wall below it can hold more of the ring
    // than the table does. Shares are of the whole ring: a few stray points
    // left after the table are not a wall.
    let up = base_from_camera.inverse_transform_vector(&V3::z());
    let min_up = cfg.max_support_tilt_deg.to_radians().cos();
    let count = |share: f64| (share * ring.len() as f64).ceil() as usize;
    let mut planes: Vec<(Plane, f64)> = Vec::new();
    let mut rest: Vec<V3> = ring.iter().map(|s| s.p).collect();
    let searches = [(cfg.min_support_share, Some((up, min_up))), (cfg.min_plane_share, None), (cfg.min_plane_share / 2.0, None)];
    for (share, upright) in searches {
        if planes.len() == 2 {
            break;
        }
        let Some((pl, rms)) = fit_plane(&rest, count(share), upright, cfg) else { continue };
        rest.retain(|p| pl.distance(p).abs() >= cfg.plane_inlier_m);
        // Background lies behind the object: a plane other than the
        // support with much of the box behind it slices through the object
        // (neighbours' faces line up that way) and is not removed. (Below
        // the support is background: the wall under a table's edge.)
        let behind = in_box.iter().filter(|s| pl.distance(&s.p) < -cfg.plane_inlier_m).count();
        if upright.is_none() && !planes.is_empty() && (behind as f64) > 0.1 * in_box.len() as f64 {
            continue;
        }
        planes.push((pl, rms));
    }
    let candidates = in_box.len();
    let kept: Vec<Sample> = in_box.iter().copied().filter(|s| planes.iter().all(|(pl, rms)| pl.distance(&s.p) > cfg.plane_clearance_m.max(3.0 * rms))).collect();
    let background = candidates - kept.len();
    let around: Vec<Sample> = ring.iter().copied().filter(|s| planes.iter().all(|(pl, rms)| pl.distance(&s.p) > cfg.plane_clearance_m.max(3.0 * rms))).collect();
    let (object, spill) = central_component(&kept, &around, &inner, cfg);
    if object.len() < cfg.min_points {
        return Err(LocalizeError::TooFewPoints { found: object.len(), needed: cfg.min_points });
    }

    let points: Vec<P3> = object.iter().map(|s| base_from_camera * P3::from(s.p)).collect();
    let centroid = P3::from(points.iter().map(|p| p.coords).sum::<V3>() / points.len() as f64);
    let axis = |i: usize| -> f64 {
        let v: Vec<f64> = points.iter().map(|p| p[i]).collect();
        percentile(&v, 0.98) - percentile(&v, 0.02)
    };
    let extent = V3::new(axis(0), axis(1), axis(2));
    let base_planes: Vec<Plane> = planes.iter().map(|(p, _)| p.transformed(base_from_camera)).collect();
    let upright = base_planes.iter().copied().find(|s| s.normal.z >= min_up);
    let support = upright.or(base_planes.first().copied());
    let camera_origin = P3::from(base_from_camera.translation.vector);
    let over_support = upright.map(|s| {
        let heights: Vec<f64> = points.iter().map(|p| s.distance(&p.coords)).collect();
        let top = percentile(&heights, 0.98);
        (s, heights, top)
    });
    let height_m = over_support.as_ref().map(|(_, _, top)| *top);
    let (target, method, top_aspect) = match over_support {
        Some((s, heights, top)) => {
            // From its box only when the box holds all of it: one cut by the
            // image edge says nothing about the extreme beyond.
            let whole = full.x0 > 1.0 && full.y0 > 1.0 && full.x1 < cw - 1.0 && full.y1 < ch - 1.0;
            match (whole && top < cfg.flat_max_height_m).then(|| flat_centre(geom, &full, base_from_camera, &s, top)).flatten() {
                Some(t) => (t, CentreMethod::Flat, None),
                None => {
                    // Its height is its top over the support: measured only
                    // if its surface reaches the box's upper side.
                    if let Some(gap) = top_gap(geom, &object, &in_box, &card_px, density, &inner, &full, &base_from_camera.inverse_transform_vector(&s.normal)).filter(|g| *g > cfg.max_top_gap) {
                        return Err(LocalizeError::TopNotMeasured(gap));
                    }
                    upright_centre(&points, &heights, top, &centroid, &s, &camera_origin)
                }
            }
        }
        // The visible surface's centroid lies in front of the object's
        // centre (a goal 85 mm off on a generated table): no target.
        None => return Err(LocalizeError::NoSupport),
    };
    Ok(Localization { target, method, centroid, extent, points, support, depth_coverage: coverage, candidates, background, card_points, spill, height_m, top_aspect })
}

pub use crate::stats::percentile;

fn median(v: Vec<f64>) -> Option<f64> {
    (!v.is_empty()).then(|| percentile(&v, 0.5))
}

#[cfg(test)]
mod tests;
