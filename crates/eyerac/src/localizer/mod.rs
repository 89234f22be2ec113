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

pub mod lens;
pub mod service;

use nalgebra as na;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::schema::{BoundingBox, CameraInfo, DepthImage, Intrinsics, Pose, Quaternion, Transform, Vector3};
pub use lens::Lens;

pub type Iso = na::Isometry3<f64>;
pub type V3 = na::Vector3<f64>;
pub type P3 = na::Point3<f64>;

/// The RGB-D camera's geometry from its `CameraInfo`.
#[derive(Debug, Clone, PartialEq)]
pub struct RgbdGeometry {
    pub color: Lens,
    pub depth: Lens,
    /// Depth camera frame → colour camera frame.
    pub color_from_depth: Iso,
    pub depth_scale: f64,
}

pub fn iso_of_pose(p: &Pose) -> Result<Iso, String> {
    iso_of(&p.position, &p.orientation)
}

pub fn iso_of_transform(t: &Transform) -> Result<Iso, String> {
    iso_of(&t.translation, &t.rotation)
}

fn iso_of(t: &Vector3, q: &Quaternion) -> Result<Iso, String> {
    let v = [t.x, t.y, t.z, q.x, q.y, q.z, q.w];
    if !v.iter().all(|x| x.is_finite()) {
        return Err("pose has non-finite values".into());
    }
    let q = na::Quaternion::new(q.w, q.x, q.y, q.z);
    let n = q.norm();
    // A unit quaternion sent as f64 is within 1e-6 of norm 1; anything
    // further off is a wrong message, not rounding.
    if (n - 1.0).abs() > 1e-3 {
        return Err(format!("rotation quaternion has norm {n:.4}, not 1"));
    }
    Ok(Iso::from_parts(na::Translation3::new(t.x, t.y, t.z), na::UnitQuaternion::new_normalize(q)))
}

pub fn pose_of_iso(p: &Iso) -> Pose {
    let q = p.rotation.quaternion();
    Pose { position: Vector3 { x: p.translation.x, y: p.translation.y, z: p.translation.z }, orientation: Quaternion { x: q.i, y: q.j, z: q.k, w: q.w } }
}

impl RgbdGeometry {
    pub fn from_camera_info(c: &CameraInfo) -> Result<Self, String> {
        let scale = c.depth_scale as f64;
        if !(scale.is_finite() && scale > 0.0) {
            return Err(format!("camera_info: depth_scale {scale} is not positive"));
        }
        Ok(Self {
            color: Lens::new(&c.color).map_err(|e| format!("camera_info colour: {e}"))?,
            depth: Lens::new(&c.depth).map_err(|e| format!("camera_info depth: {e}"))?,
            color_from_depth: iso_of_transform(&c.color_from_depth).map_err(|e| format!("camera_info color_from_depth: {e}"))?,
            depth_scale: scale,
        })
    }

    pub fn color_intrinsics(&self) -> &Intrinsics {
        &self.color.intrinsics
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct LocalizerConfig {
    /// The box is shrunk by this share of its size on each side before
    /// collecting points: detector boxes carry background at their rim.
    pub box_margin: f64,
    /// Width of the ring around the box where the support plane is sought,
    /// as a share of the box's size.
    pub ring: f64,
    /// Object points needed for a result.
    pub min_points: usize,
    /// Share of the box (in the depth field of view) that must have depth.
    pub min_depth_coverage: f64,
    /// Share of the box that may lie outside the depth field of view.
    pub max_outside_fov: f64,
    /// RANSAC inlier distance for the support plane.
    pub plane_inlier_m: f64,
    /// Points closer to the support plane than this, or than 3× the plane
    /// fit's RMS residual (the depth noise), are background. Small, so that
    /// flat objects (a fork is 8 mm thick) stay.
    pub plane_clearance_m: f64,
    /// Share of the ring's points a background plane must explain to be used.
    pub min_plane_share: f64,
    /// Share of the ring's points the support (a near-horizontal plane)
    /// must explain: less than another plane's, as near a table's far edge
    /// it may show in only the ring's lower part.
    pub min_support_share: f64,
    pub ransac_iterations: usize,
    /// Neighbouring depth pixels belong to one surface when their depths
    /// differ by less than `jump_m + jump_per_m · z`.
    pub jump_m: f64,
    pub jump_per_m: f64,
    /// Depth readings outside this range are ignored (metres).
    pub min_depth_m: f64,
    pub max_depth_m: f64,
    /// A plane counts as a support (table) when its normal is within this
    /// angle of the base frame's +z (robot bases are z-up).
    pub max_support_tilt_deg: f64,
    /// The pictogram card's quad (from the matcher) is grown by this share
    /// of its size before its depth is left out: edge pixels mix card and
    /// what is behind it.
    pub card_margin: f64,
    /// Objects whose top is lower than this over their support (a fork, a
    /// spoon: 8 mm) are within the depth noise of the table: their centre
    /// is where the box's centre ray meets the support, not their points'.
    pub flat_max_height_m: f64,
    /// An upright object's surface must reach this close to the box's top
    /// (share of the box): its height is measured there.
    pub max_top_gap: f64,
    pub seed: u64,
}

impl Default for LocalizerConfig {
    fn default() -> Self {
        Self {
            box_margin: 0.0,
            ring: 0.35,
            min_points: 40,
            min_depth_coverage: 0.35,
            max_outside_fov: 0.2,
            plane_inlier_m: 0.008,
            plane_clearance_m: 0.004,
            min_plane_share: 0.3,
            min_support_share: 0.1,
            ransac_iterations: 200,
            jump_m: 0.012,
            jump_per_m: 0.015,
            min_depth_m: 0.15,
            max_depth_m: 4.0,
            max_support_tilt_deg: 25.0,
            card_margin: 0.1,
            flat_max_height_m: 0.015,
            max_top_gap: 0.15,
            seed: 0x10CA_712E,
        }
    }
}

impl LocalizerConfig {
    /// From `LOCALIZER_*` settings (a dataflow's `env:`); missing → default.
    pub fn from_settings(get: impl Fn(&str) -> Option<String>) -> Result<Self, String> {
        let d = Self::default();
        let f = |key: &str, default: f64| crate::settings::number(&get, key, default);
        let share = |key: &str, default: f64| -> Result<f64, String> {
            let v = f(key, default)?;
            if (0.0..=1.0).contains(&v) { Ok(v) } else { Err(format!("{key}={v}: expected a share in [0, 1]")) }
        };
        let cfg = Self {
            box_margin: f("LOCALIZER_BOX_MARGIN", d.box_margin)?,
            ring: f("LOCALIZER_RING", d.ring)?,
            min_points: crate::settings::parse(&get, "LOCALIZER_MIN_POINTS", d.min_points)?,
            min_depth_coverage: share("LOCALIZER_MIN_DEPTH_COVERAGE", d.min_depth_coverage)?,
            max_outside_fov: share("LOCALIZER_MAX_OUTSIDE_FOV", d.max_outside_fov)?,
            plane_inlier_m: f("LOCALIZER_PLANE_INLIER_M", d.plane_inlier_m)?,
            plane_clearance_m: f("LOCALIZER_PLANE_CLEARANCE_M", d.plane_clearance_m)?,
            min_plane_share: share("LOCALIZER_MIN_PLANE_SHARE", d.min_plane_share)?,
            min_support_share: share("LOCALIZER_MIN_SUPPORT_SHARE", d.min_support_share)?,
            ransac_iterations: crate::settings::parse(&get, "LOCALIZER_RANSAC_ITERATIONS", d.ransac_iterations)?,
            jump_m: f("LOCALIZER_JUMP_M", d.jump_m)?,
            jump_per_m: f("LOCALIZER_JUMP_PER_M", d.jump_per_m)?,
            min_depth_m: f("LOCALIZER_MIN_DEPTH_M", d.min_depth_m)?,
            max_depth_m: f("LOCALIZER_MAX_DEPTH_M", d.max_depth_m)?,
            max_support_tilt_deg: f("LOCALIZER_MAX_SUPPORT_TILT_DEG", d.max_support_tilt_deg)?,
            card_margin: share("LOCALIZER_CARD_MARGIN", d.card_margin)?,
            flat_max_height_m: f("LOCALIZER_FLAT_MAX_HEIGHT_M", d.flat_max_height_m)?,
            max_top_gap: share("LOCALIZER_MAX_TOP_GAP", d.max_top_gap)?,
            seed: d.seed,
        };
        if !(0.0..0.5).contains(&cfg.box_margin) {
            return Err(format!("LOCALIZER_BOX_MARGIN={}: expected [0, 0.5)", cfg.box_margin));
        }
        if !(cfg.min_depth_m > 0.0 && cfg.max_depth_m > cfg.min_depth_m) {
            return Err(format!("LOCALIZER_MIN_DEPTH_M/MAX_DEPTH_M: {}..{} is not a range", cfg.min_depth_m, cfg.max_depth_m));
        }
        if cfg.ring < 0.0 || cfg.plane_inlier_m <= 0.0 || cfg.plane_clearance_m <= 0.0 || cfg.jump_m <= 0.0 || cfg.jump_per_m < 0.0 || cfg.min_points == 0 {
            return Err("LOCALIZER_RING, _PLANE_INLIER_M, _PLANE_CLEARANCE_M, _JUMP_M, _JUMP_PER_M, _MIN_POINTS must be positive".into());
        }
        Ok(cfg)
    }
}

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
    /// No support plane: the visible surface's centroid.
    Centroid,
}

impl CentreMethod {
    pub fn as_str(self) -> &'static str {
        match self {
            Self::TopFace => "top-face",
            Self::Cylinder => "cylinder",
            Self::Prism => "prism",
            Self::Flat => "flat",
            Self::Centroid => "centroid",
        }
    }
}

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
    fn transformed(&self, t: &Iso) -> Plane {
        let n = t.rotation * self.normal;
        let p0 = t * P3::from(-self.normal * self.d);
        Plane { normal: n, d: -n.dot(&p0.coords) }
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
    let object = central_component(&kept, &around, &inner, cfg);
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
    let (target, method) = match upright {
        Some(s) => {
            let heights: Vec<f64> = points.iter().map(|p| s.distance(&p.coords)).collect();
            let top = percentile(&heights, 0.98);
            // From its box only when the box holds all of it: one cut by the
            // image edge says nothing about the extreme beyond.
            let whole = full.x0 > 1.0 && full.y0 > 1.0 && full.x1 < cw - 1.0 && full.y1 < ch - 1.0;
            match (whole && top < cfg.flat_max_height_m).then(|| flat_centre(geom, &full, base_from_camera, &s, top)).flatten() {
                Some(t) => (t, CentreMethod::Flat),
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
        None => (Iso::translation(centroid.x, centroid.y, centroid.z), CentreMethod::Centroid),
    };
    Ok(Localization { target, method, centroid, extent, points, support, depth_coverage: coverage, candidates, background, card_points })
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

/// The connected surface (depth-grid neighbours without a depth jump) that
/// is the box's object: many points, many in the middle half of the box,
/// and few continuing outside it — a nearer object reaching into the box
/// (an occluder) spills over its edge, the boxed object does not.
fn central_component(in_box: &[Sample], around: &[Sample], inner: &Rect, cfg: &LocalizerConfig) -> Vec<Sample> {
    if in_box.is_empty() {
        return Vec::new();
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
    in_box.iter().zip(&label).filter(|(_, l)| **l == best).map(|(s, _)| *s).collect()
}

/// Centre of an object standing on `support`: half its height up, and
/// horizontally a fitted circle's centre (cylinders) or the midpoint of the
/// outermost edges (prisms).
/// `heights`: each point's over the support; `top` their 98th percentile.
fn upright_centre(points: &[P3], heights: &[f64], top: f64, centroid: &P3, support: &Plane, camera: &P3) -> (Iso, CentreMethod) {
    let n = support.normal;
    let to_obj = centroid - camera;
    let view = to_obj - n * n.dot(&to_obj);
    let Some(v) = view.try_normalize(1e-6) else {
        // Looking straight down: no horizontal direction to work with.
        return (Iso::translation(centroid.x, centroid.y, centroid.z), CentreMethod::Centroid);
    };
    let l = n.cross(&v);
    // Horizontal coordinates in the plane: (lateral, along the view).
    let xy: Vec<[f64; 2]> = points.iter().map(|p| [l.dot(&p.coords), v.dot(&p.coords)]).collect();
    let lat: Vec<f64> = xy.iter().map(|q| q[0]).collect();
    let (s_lo, s_hi) = (percentile(&lat, 0.02), percentile(&lat, 0.98));
    let width = s_hi - s_lo;
    // Seen from above, the top face shows whole: its middle is the centre.
    let cap: Vec<[f64; 2]> = xy.iter().zip(heights).filter(|(_, h)| **h > top - CAP_BAND_M).map(|(q, _)| *q).collect();
    let cap_lat: Vec<f64> = cap.iter().map(|q| q[0]).collect();
    let cap_width = percentile(&cap_lat, 0.98) - percentile(&cap_lat, 0.02);
    let side: Vec<[f64; 2]> = xy.iter().zip(heights).filter(|(_, h)| **h <= top - CAP_BAND_M).map(|(q, _)| *q).collect();
    let (centre_xy, method) = if cap.len() >= 20 && cap_width >= 0.6 * width {
        // The middle of its extent, not its mean: a centrally symmetric face
        // (disc, rectangle) has its centre there whatever the pixel density,
        // and the side wall's top rim projects inside the face's outline.
        let cap_d: Vec<f64> = cap.iter().map(|q| q[1]).collect();
        let mid = |v: &[f64]| (percentile(v, 0.01) + percentile(v, 0.99)) / 2.0;
        ([mid(&cap_lat), mid(&cap_d)], CentreMethod::TopFace)
    } else {
        match fit_circle(&side) {
            // A cylinder's visible arc: radius about half the silhouette width, small residual.
            Some((c, r, rms)) if (r - width / 2.0).abs() < 0.2 * width && rms < 0.004f64.max(0.08 * r) => (c, CentreMethod::Cylinder),
            _ => {
                let band = 0.06 * width;
                let mean_d = |pick: &dyn Fn(f64) -> bool| {
                    let d: Vec<f64> = xy.iter().filter(|q| pick(q[0])).map(|q| q[1]).collect();
                    d.iter().sum::<f64>() / d.len().max(1) as f64
                };
                let d_lo = mean_d(&|s| s <= s_lo + band);
                let d_hi = mean_d(&|s| s >= s_hi - band);
                ([(s_lo + s_hi) / 2.0, (d_lo + d_hi) / 2.0], CentreMethod::Prism)
            }
        }
    };
    // Back to 3D: the plane's foot point plus the three coordinates.
    let foot = -n * support.d;
    let along_n = n.dot(&foot) + top / 2.0;
    let c = l * centre_xy[0] + v * centre_xy[1] + n * along_n;
    (Iso::from_parts(na::Translation3::from(c), upright_rotation(&n, &v)), method)
}

/// A flat object's centre from its box alone (its surface is within the
/// depth noise of the table): the rays through the middles of the box's
/// four edges meet the object's near extreme on the support, its far one at
/// its top and its sides half-way up; the centre is midway between each
/// pair — not the box centre's ray, which perspective pulls towards the
/// camera.
fn flat_centre(geom: &RgbdGeometry, b: &Rect, base_from_camera: &Iso, support: &Plane, height: f64) -> Option<Iso> {
    let origin = base_from_camera.translation.vector;
    let n = support.normal;
    let hit = |u: f64, v: f64, up: f64| -> Option<V3> {
        let dir = base_from_camera.rotation * geom.color.deproject(u, v, 1.0);
        let denom = n.dot(&dir);
        let t = -(n.dot(&origin) + support.d - up) / denom;
        (denom.abs() > 1e-6 && t > 0.0).then(|| origin + dir * t)
    };
    let (cx, cy) = ((b.x0 + b.x1) / 2.0, (b.y0 + b.y1) / 2.0);
    let h2 = height / 2.0;
    let [near, far, left, right] = [hit(cx, b.y1, 0.0)?, hit(cx, b.y0, height)?, hit(b.x0, cy, h2)?, hit(b.x1, cy, h2)?];
    let mid = hit(cx, cy, h2)?;
    let view = ((mid - origin) - n * n.dot(&(mid - origin))).try_normalize(1e-6)?;
    let lat = n.cross(&view);
    let c = mid + view * ((view.dot(&near) + view.dot(&far)) / 2.0 - view.dot(&mid)) + lat * ((lat.dot(&left) + lat.dot(&right)) / 2.0 - lat.dot(&mid));
    Some(Iso::from_parts(na::Translation3::from(c), upright_rotation(&n, &view)))
}

/// The upright target frame: x the horizontal viewing direction `v`, z the
/// support's normal `n`.
fn upright_rotation(n: &V3, v: &V3) -> na::UnitQuaternion<f64> {
    let l = n.cross(v);
    na::UnitQuaternion::from_rotation_matrix(&na::Rotation3::from_matrix_unchecked(na::Matrix3::from_columns(&[*v, l, *n])))
}

/// Points this close to an object's top height are its top face.
const CAP_BAND_M: f64 = 0.008;

/// Least-squares circle (Kåsa, then Gauss–Newton on the geometric error):
/// centre, radius, RMS residual.
fn fit_circle(xy: &[[f64; 2]]) -> Option<([f64; 2], f64, f64)> {
    if xy.len() < 10 {
        return None;
    }
    let m = xy.len() as f64;
    let (mx, my) = (xy.iter().map(|q| q[0]).sum::<f64>() / m, xy.iter().map(|q| q[1]).sum::<f64>() / m);
    // Kåsa: x² + y² + D x + E y + F = 0, centred for conditioning.
    let mut a = na::Matrix3::zeros();
    let mut b = na::Vector3::zeros();
    for q in xy {
        let (x, y) = (q[0] - mx, q[1] - my);
        let row = na::Vector3::new(x, y, 1.0);
        a += row * row.transpose();
        b += row * -(x * x + y * y);
    }
    let s = a.lu().solve(&b)?;
    let (mut cx, mut cy) = (-s[0] / 2.0, -s[1] / 2.0);
    let mut r = (cx * cx + cy * cy - s[2]).max(0.0).sqrt();
    for _ in 0..10 {
        let mut jtj = na::Matrix3::zeros();
        let mut jtr = na::Vector3::zeros();
        for q in xy {
            let (dx, dy) = (q[0] - mx - cx, q[1] - my - cy);
            let d = (dx * dx + dy * dy).sqrt().max(1e-12);
            let j = na::Vector3::new(-dx / d, -dy / d, -1.0);
            let res = d - r;
            jtj += j * j.transpose();
            jtr += j * res;
        }
        let step = jtj.lu().solve(&jtr)?;
        cx -= step[0];
        cy -= step[1];
        r -= step[2];
    }
    let rms = (xy.iter().map(|q| (((q[0] - mx - cx).powi(2) + (q[1] - my - cy).powi(2)).sqrt() - r).powi(2)).sum::<f64>() / m).sqrt();
    (r.is_finite() && r > 0.0).then_some(([cx + mx, cy + my], r, rms))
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
