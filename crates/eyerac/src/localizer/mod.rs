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
pub mod service;

use nalgebra as na;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::schema::{BoundingBox, CameraInfo, DepthImage, Intrinsics, Pose, Quaternion, Transform, Vector3};
pub use camera::{RgbdGeometry, iso_of_pose, iso_of_transform, pose_of_iso};
use centre::*;
pub use config::LocalizerConfig;
pub use lens::{GeometryError, Lens};
pub use plane::{Plane, fit_plane};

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

#[derive(Debug, Clone, Copy)]
struct Sample {
    /// Depth-grid position.
    col: u32,
    row: u32,
    /// Colour-camera frame.
    p: V3,
    /// Colour pixel.
    px: [f64; 2],
}

#[derive(Debug, Clone, Copy)]
struct Rect {
    x0: f64,
    y0: f64,
    x1: f64,
    y1: f64,
}

impl Rect {
    fn contains(&self, p: [f64; 2]) -> bool {
        p[0] >= self.x0 && p[0] < self.x1 && p[1] >= self.y0 && p[1] < self.y1
    }
    fn grown(&self, by: f64, w: f64, h: f64) -> Rect {
        let (gx, gy) = ((self.x1 - self.x0) * by, (self.y1 - self.y0) * by);
        Rect { x0: (self.x0 - gx).max(0.0), y0: (self.y0 - gy).max(0.0), x1: (self.x1 + gx).min(w), y1: (self.y1 + gy).min(h) }
    }
    fn area(&self) -> f64 {
        (self.x1 - self.x0).max(0.0) * (self.y1 - self.y0).max(0.0)
    }
}

/// A convex quadrilateral in colour pixels (TL, TR, BR, BL), grown about
/// its centre.
#[derive(Debug, Clone, Copy)]
struct Quad([[f64; 2]; 4]);

impl Quad {
    fn grown(q: &[[f32; 2]; 4], by: f64) -> Option<Quad> {
        let q = q.map(|p| [p[0] as f64, p[1] as f64]);
        if !q.iter().flatten().all(|v| v.is_finite()) {
            return None;
        }
        let c = [q.iter().map(|p| p[0]).sum::<f64>() / 4.0, q.iter().map(|p| p[1]).sum::<f64>() / 4.0];
        Some(Quad(q.map(|p| [c[0] + (p[0] - c[0]) * (1.0 + 2.0 * by), c[1] + (p[1] - c[1]) * (1.0 + 2.0 * by)])))
    }
    /// Inside: on the same side of all four edges (either winding).
    fn contains(&self, p: [f64; 2]) -> bool {
        let side = |i: usize| {
            let (a, b) = (self.0[i], self.0[(i + 1) % 4]);
            (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
        };
        let s = [side(0), side(1), side(2), side(3)];
        s.iter().all(|&v| v >= 0.0) || s.iter().all(|&v| v <= 0.0)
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

/// How far short of the box's upper side — the side the image direction of
/// `up` (colour camera frame) points to most — the object's measured
/// surface ends, as a share of the box's size across that side, where what
/// lies between is not seen past the object: depth holes (nearer than the
/// depth camera's range, a grazing face) or something nearer (hiding it).
/// Its height would come out short; so it would where that side is the
/// image's border (1: the whole box). `None`: looking straight down (no
/// such side), or the object ends there (the background beyond it has
/// depth).
fn top_gap(geom: &RgbdGeometry, object: &[Sample], in_box: &[Sample], card_px: &[[f64; 2]], density: f64, r: &Rect, full: &Rect, up: &V3) -> Option<f64> {
    let c = object.iter().map(|s| s.p).sum::<V3>() / object.len().max(1) as f64;
    let (a, b) = (geom.color.project(&c)?, geom.color.project(&(c + up * 0.05))?);
    let d = [b[0] - a[0], b[1] - a[1]];
    if d[0].hypot(d[1]) < 1.0 {
        return None;
    }
    // The pixel coordinate across that side, and +1 where it grows towards it.
    let axis = if d[0].abs() > d[1].abs() { 0 } else { 1 };
    let sign = if d[axis] > 0.0 { 1.0 } else { -1.0 };
    let side_of = |q: &Rect| match (axis, sign > 0.0) {
        (0, true) => q.x1,
        (0, false) => q.x0,
        (_, true) => q.y1,
        (_, false) => q.y0,
    };
    let (side, size) = (side_of(r), [r.x1 - r.x0, r.y1 - r.y0][axis]);
    // The box on the image's border there (`full`: not shrunk by the
    // margin): the top may be beyond it.
    let border = if sign > 0.0 { [geom.color.intrinsics.width, geom.color.intrinsics.height][axis] as f64 } else { 0.0 };
    if (side_of(full) - border).abs() <= 1.0 {
        return Some(1.0);
    }
    let reach: Vec<f64> = object.iter().map(|s| sign * s.px[axis]).collect();
    let reach = percentile(&reach, 0.995);
    let gap = ((sign * side - reach) / size.max(1.0)).max(0.0);
    // The strip between, across the object's width: seen past the object
    // where it has depth no nearer than the object (or the card's).
    let along: Vec<f64> = object.iter().map(|s| s.px[1 - axis]).collect();
    let (lo, hi) = (percentile(&along, 0.05), percentile(&along, 0.95));
    let in_strip = |p: [f64; 2]| sign * p[axis] > reach && (lo..=hi).contains(&p[1 - axis]);
    let nearest = percentile(&object.iter().map(|s| s.p.z).collect::<Vec<_>>(), 0.05);
    let seen = in_box.iter().filter(|s| in_strip(s.px) && s.p.z >= nearest).count() + card_px.iter().filter(|p| in_strip(**p)).count();
    let expected = (sign * side - reach).max(0.0) * (hi - lo) * density;
    ((seen as f64) < 0.5 * expected).then_some(gap)
}

/// Share of `r` (colour pixels) whose ray at depth `z` falls inside the depth image.
fn fov_share(geom: &RgbdGeometry, r: &Rect, z: f64) -> f64 {
    const N: usize = 12;
    let to_depth = geom.color_from_depth.inverse();
    let mut inside = 0;
    for i in 0..N {
        for j in 0..N {
            let u = r.x0 + (r.x1 - r.x0) * (i as f64 + 0.5) / N as f64;
            let v = r.y0 + (r.y1 - r.y0) * (j as f64 + 0.5) / N as f64;
            let p = to_depth * P3::from(geom.color.deproject(u, v, z));
            if geom.depth.project(&p.coords).is_some_and(|q| geom.depth.contains(q)) {
                inside += 1;
            }
        }
    }
    inside as f64 / (N * N) as f64
}

/// The connected surface (depth-grid neighbours without a depth jump) that
/// is the box's object: many points, many in the middle half of the box,
/// and few continuing outside it — a nearer object reaching into the box
/// (an occluder) spills over its edge, the boxed object does not. With the
/// chosen surface's spill: its points in the ring over all its points.
fn central_component(in_box: &[Sample], around: &[Sample], inner: &Rect, cfg: &LocalizerConfig) -> (Vec<Sample>, f64) {
    if in_box.is_empty() {
        return (Vec::new(), 0.0);
    }
    let samples: Vec<Sample> = in_box.iter().chain(around).copied().collect();
    let n_in = in_box.len();
    let (c0, r0) = (samples.iter().map(|s| s.col).min().unwrap_or(0), samples.iter().map(|s| s.row).min().unwrap_or(0));
    let (c1, r1) = (samples.iter().map(|s| s.col).max().unwrap_or(0), samples.iter().map(|s| s.row).max().unwrap_or(0));
    let (gw, gh) = ((c1 - c0 + 1) as usize, (r1 - r0 + 1) as usize);
    let mut grid = vec![usize::MAX; gw * gh];
    for (i, s) in samples.iter().enumerate() {
        grid[(s.row - r0) as usize * gw + (s.col - c0) as usize] = i;
    }
    let mut label = vec![usize::MAX; samples.len()];
    let mut sizes: Vec<(usize, usize, usize)> = Vec::new(); // (in-box points, central points, points outside)
    let centre = inner.grown(-0.25, f64::INFINITY, f64::INFINITY);
    let mut stack = Vec::new();
    for seed in 0..n_in {
        if label[seed] != usize::MAX {
            continue;
        }
        let id = sizes.len();
        sizes.push((0, 0, 0));
        label[seed] = id;
        stack.push(seed);
        while let Some(i) = stack.pop() {
            let s = samples[i];
            if i >= n_in {
                sizes[id].2 += 1;
            } else {
                sizes[id].0 += 1;
            }
            if i < n_in && centre.contains(s.px) {
                sizes[id].1 += 1;
            }
            let jump = cfg.jump_m + cfg.jump_per_m * s.p.z;
            let (gc, gr) = ((s.col - c0) as i64, (s.row - r0) as i64);
            for dr in -1..=1i64 {
                for dc in -1..=1i64 {
                    let (nc, nr) = (gc + dc, gr + dr);
                    if nc < 0 || nr < 0 || nc >= gw as i64 || nr >= gh as i64 {
                        continue;
                    }
                    let j = grid[nr as usize * gw + nc as usize];
                    if j != usize::MAX && label[j] == usize::MAX && (samples[j].p.z - s.p.z).abs() <= jump {
                        label[j] = id;
                        stack.push(j);
                    }
                }
            }
        }
    }
    let score = |k: usize| {
        let (inside, central, outside) = sizes[k];
        let share = inside as f64 / (inside + outside).max(1) as f64;
        (inside + central) as f64 * share * share
    };
    let best = (0..sizes.len()).max_by(|&a, &b| score(a).total_cmp(&score(b))).expect("at least one component");
    let (inside, _, outside) = sizes[best];
    let spill = outside as f64 / (inside + outside).max(1) as f64;
    (in_box.iter().zip(&label).filter(|(_, l)| **l == best).map(|(s, _)| *s).collect(), spill)
}

/// Linear-interpolated percentile `q` ∈ [0, 1] (NaN-free input).
pub fn percentile(v: &[f64], q: f64) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let pos = q.clamp(0.0, 1.0) * (s.len() - 1) as f64;
    let (i, f) = (pos.floor() as usize, pos.fract());
    if i + 1 < s.len() { s[i] * (1.0 - f) + s[i + 1] * f } else { s[i] }
}

fn median(v: Vec<f64>) -> Option<f64> {
    (!v.is_empty()).then(|| percentile(&v, 0.5))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::schema::Transform;

    /// The camera model's transforms on known points: `a_from_b` maps b's
    /// coordinates into a.
    #[test]
    fn the_camera_infos_transforms_map_known_points_the_way_their_names_say() {
        let k = Intrinsics { width: 640, height: 480, fx: 386.0, fy: 386.0, ppx: 320.0, ppy: 240.0, model: "none".into(), coeffs: vec![0.0; 5] };
        // The depth camera 59 mm to the colour camera's left (−x), turned 90° about z.
        let quarter = std::f64::consts::FRAC_1_SQRT_2;
        let info = CameraInfo {
            color: k.clone(),
            depth: k,
            color_from_depth: Transform { translation: Vector3 { x: -0.059, y: 0.0, z: 0.0 }, rotation: Quaternion { x: 0.0, y: 0.0, z: quarter, w: quarter } },
            depth_scale: 0.001,
            base_from_camera: Some(Pose { position: Vector3 { x: 0.1, y: 0.2, z: 0.5 }, orientation: Quaternion { x: 0.0, y: 0.0, z: 0.0, w: 1.0 } }),
            ..Default::default()
        };
        let geom = RgbdGeometry::from_camera_info(&info).unwrap();
        // The depth camera's origin is where it sits in the colour frame;
        // its x axis is the colour frame's y (turned 90°).
        assert!((geom.color_from_depth * P3::origin() - P3::new(-0.059, 0.0, 0.0)).norm() < 1e-12);
        assert!((geom.color_from_depth * P3::new(1.0, 0.0, 0.0) - P3::new(-0.059, 1.0, 0.0)).norm() < 1e-12);
        // The colour camera's origin in the base frame is its position there.
        let base_from_camera = iso_of_pose(info.base_from_camera.as_ref().unwrap()).unwrap();
        assert!((base_from_camera * P3::new(0.0, 0.0, 1.0) - P3::new(0.1, 0.2, 1.5)).norm() < 1e-12);
        assert_eq!(pose_of_iso(&base_from_camera), *info.base_from_camera.as_ref().unwrap());
    }
}
