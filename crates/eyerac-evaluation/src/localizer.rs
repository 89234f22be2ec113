//! Localizer accuracy against the scene simulator's ground truth: random
//! tabletops seen by the robot's RGB-D camera from random viewpoints, every
//! well-visible object localized from its (jittered) box, the result
//! compared with the object's true centre in the base frame.

use crate::EvalError;
use std::path::Path;
use std::time::Instant;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use eyerac::catalog::Catalog;
use eyerac::localizer::{CentreMethod, LocalizerConfig, P3, RgbdGeometry, localize};
use eyerac::schema::{BoundingBox, DepthImage, FrameRef};
use eyerac::stats::percentile;
use eyerac_sim::scene::camera::{Camera, look_at};
use eyerac_sim::scene::export::random_scene;
use eyerac_sim::scene::render::{depth_image, raycast};
use eyerac_sim::scene::rig::{self, RgbdModel};
use eyerac_sim::scene::spec::{ObjectLibrary, SceneSpec};
use eyerac_sim::scene::truth::{FrameTruth, frame_truth};
use eyerac_sim::scene::world::{BuildOptions, World};

/// What counts as a case: the working range and a clear view.
pub const MIN_DEPTH_M: f64 = 0.4;
pub const MAX_DEPTH_M: f64 = 1.2;
/// The share of an object the camera must see for it to be a case, by default.
pub const MIN_VISIBLE: f64 = 0.6;

#[derive(Debug, Clone)]
pub struct Case {
    pub view: usize,
    pub class: String,
    pub depth_m: f64,
    /// Share of the object the camera sees.
    pub visible: f64,
    pub result: Result<Located, String>,
    pub micros: u128,
}

/// A case the localizer located.
#[derive(Debug, Clone, Copy)]
pub struct Located {
    pub method: CentreMethod,
    /// Target error against the true centre, and the plain visible-surface
    /// centroid's error, metres.
    pub error_m: f64,
    pub centroid_error_m: f64,
    /// The chosen surface's share outside the box (`Localization::spill`).
    pub spill: f64,
    /// Its surface's height over the support (`Localization::height_m`).
    pub height_m: Option<f64>,
}

pub struct EvalOptions {
    pub views: usize,
    pub seed: u64,
    /// Each box side moves by up to this share of the box's size (detector noise).
    pub box_jitter: f64,
    /// Leave the pictogram cards out of the scenes (what they cost).
    pub without_cards: bool,
    /// Do not tell the localizer where the cards are (as without a
    /// matcher homography: a secondary object, an in-the-wild match).
    pub hide_card_quads: bool,
    /// Objects seen less than this share are left out (`MIN_VISIBLE`);
    /// lower, the cases include objects behind others.
    pub min_visible: f64,
}

pub fn evaluate(templates: &[SceneSpec], lib: &ObjectLibrary, catalog: &Catalog, icons: &Path, opts: &EvalOptions, cfg: &LocalizerConfig) -> Result<Vec<Case>, EvalError> {
    if templates.is_empty() {
        return Err(EvalError::invalid("the localizer benchmark", "no scene templates"));
    }
    let mut rng = ChaCha8Rng::seed_from_u64(opts.seed);
    // The cards' jitter from its own stream: the scenes stay the same with
    // or without card quads.
    let mut card_rng = ChaCha8Rng::seed_from_u64(opts.seed ^ 0xCA2D);
    let mut cases = Vec::new();
    for view in 0..opts.views {
        let model = rig::d455(if view % 2 == 0 { "d455-640x480" } else { "d455-1280x720" })?;
        let scene = random_scene(&mut rng, templates, lib, catalog);
        let world = World::build(&scene, lib, catalog, icons, &BuildOptions { without_pictograms: opts.without_cards, ..BuildOptions::default() })?;
        let target = P3::new(scene.table.centre[0] + rng.random_range(-0.2..0.2), scene.table.centre[1] + rng.random_range(-0.25..0.25), 0.03);
        // An eye-in-hand camera over the table: 0.5–1.0 m off, 25–60° down.
        let dist = rng.random_range(0.5..1.0);
        let az = (180.0f64 + rng.random_range(-35.0..35.0)).to_radians();
        let el = rng.random_range(25.0f64..60.0).to_radians();
        let eye = target + nalgebra::Vector3::new(az.cos() * el.cos(), az.sin() * el.cos(), el.sin()) * dist;
        let roll = rng.random_range(-0.15..0.15);
        let RobotView { geom, depth, base_from_camera, truth } = robot_view(&world, &model, eye, target, roll, view as u64, opts.seed ^ view as u64)?;
        let (w, h) = (model.color.width, model.color.height);
        for o in &truth.objects {
            let Some(b) = o.bbox else { continue };
            // Objects cut by the image edge are left out: their box shows part of them.
            let inside = b[0] > 0 && b[1] > 0 && b[0] + b[2] < w && b[1] + b[3] < h;
            if !inside || o.visible_fraction < opts.min_visible || !(MIN_DEPTH_M..=MAX_DEPTH_M).contains(&o.depth_m) {
                continue;
            }
            let mut j = |size: u32| rng.random_range(-opts.box_jitter..=opts.box_jitter) * size as f64;
            let (x0, y0) = (b[0] as f64 + j(b[2]), b[1] as f64 + j(b[3]));
            let (x1, y1) = ((b[0] + b[2]) as f64 + j(b[2]), (b[1] + b[3]) as f64 + j(b[3]));
            let bbox = BoundingBox { x: x0 as f32, y: y0 as f32, width: (x1 - x0) as f32, height: (y1 - y0) as f32, confidence: 0.9, label: o.class.clone() };
            // The card as the matcher's homography places it: its corners,
            // each off by up to the same share as the box's sides.
            let card = truth.pictograms.iter().find(|p| p.object_id == o.id && p.bbox.is_some()).and_then(|p| p.corners_px);
            let card = card.filter(|_| !opts.hide_card_quads).map(|q| {
                let size = ((q[2][0] - q[0][0]).powi(2) + (q[2][1] - q[0][1]).powi(2)).sqrt() / std::f64::consts::SQRT_2;
                let mut j = || (card_rng.random_range(-opts.box_jitter..=opts.box_jitter) * size) as f32;
                q.map(|c| [c[0] as f32 + j(), c[1] as f32 + j()])
            });
            let t0 = Instant::now();
            let r = localize(&geom, &depth, &bbox, card.as_ref(), &base_from_camera, cfg);
            let micros = t0.elapsed().as_micros();
            let truth_p = P3::from(o.position);
            // The localizer as the system applies it: the catalog's sizes
            // refuse what no object of the class measures (an occluder).
            let r = r.map_err(|e| e.to_string()).and_then(|l| match catalog.implausible(&o.class, &l.measured()) {
                Some(why) => Err(why),
                None => Ok(l),
            });
            let result = r.map(|l| Located {
                method: l.method,
                error_m: (l.target.translation.vector - truth_p.coords).norm(),
                centroid_error_m: (l.centroid - truth_p).norm(),
                spill: l.spill,
                height_m: l.height_m,
            });
            cases.push(Case { view, class: o.class.clone(), depth_m: o.depth_m, visible: o.visible_fraction, result, micros });
        }
    }
    Ok(cases)
}

/// What the robot's RGB-D camera gives for one view of a world.
pub struct RobotView {
    pub geom: RgbdGeometry,
    pub depth: DepthImage,
    /// The colour camera's pose in the base frame.
    pub base_from_camera: eyerac::localizer::Iso,
    pub truth: FrameTruth,
}

/// The robot's colour camera at `eye` looking at `target` (base frame),
/// rolled by `roll` radians about its axis; the depth camera beside it as
/// `model` places it, its noise seeded by `noise_seed`.
pub fn robot_view(world: &World, model: &RgbdModel, eye: P3, target: P3, roll: f64, frame_index: u64, noise_seed: u64) -> Result<RobotView, EvalError> {
    let color = Camera::new(model.color.clone(), look_at(eye, target) * nalgebra::UnitQuaternion::from_euler_angles(0.0, 0.0, roll));
    let depth_cam = Camera::new(model.depth.clone(), color.pose * model.color_from_depth);
    let ids = raycast(world, &color, false);
    let truth = frame_truth(world, &color, &ids, "robot", frame_index, 0.0);
    let raw = depth_image(&raycast(world, &depth_cam, false), model, noise_seed);
    let depth = DepthImage::from_units(model.depth.width, model.depth.height, &raw, model.depth_scale, FrameRef::default());
    let geom = RgbdGeometry::from_camera_info(&model.camera_info(None, 0.0))?;
    Ok(RobotView { geom, depth, base_from_camera: color.pose, truth })
}

/// Median and 95th percentile of the target errors of located cases.
pub fn error_stats(cases: &[&Case]) -> Option<(f64, f64)> {
    let e: Vec<f64> = cases.iter().filter_map(|c| c.result.as_ref().ok().map(|r| r.error_m)).collect();
    (!e.is_empty()).then(|| (percentile(&e, 0.5), percentile(&e, 0.95)))
}

/// The report table: overall, per distance band, per class, per method.
pub fn report(cases: &[Case]) -> String {
    let mut out = String::new();
    let row = |name: &str, cs: Vec<&Case>| -> String {
        let ok: Vec<&Located> = cs.iter().filter_map(|c| c.result.as_ref().ok()).collect();
        let e: Vec<f64> = ok.iter().map(|r| r.error_m * 1e3).collect();
        let ec: Vec<f64> = ok.iter().map(|r| r.centroid_error_m * 1e3).collect();
        let f = |v: &[f64], q: f64| if v.is_empty() { "-".to_string() } else { format!("{:.1}", percentile(v, q)) };
        format!("{name:<18} {:>5} {:>6} {:>8} {:>8} {:>8} {:>10}\n", cs.len(), cs.len() - ok.len(), f(&e, 0.5), f(&e, 0.95), f(&e, 1.0), f(&ec, 0.5))
    };
    out += &format!("{:<18} {:>5} {:>6} {:>8} {:>8} {:>8} {:>10}\n", "cases", "n", "failed", "p50 mm", "p95 mm", "max mm", "centroid50");
    out += &row("all", cases.iter().collect());
    for (lo, hi) in [(0.4, 0.6), (0.6, 0.8), (0.8, 1.0), (1.0, 1.2)] {
        out += &row(&format!("depth {lo:.1}-{hi:.1} m"), cases.iter().filter(|c| c.depth_m >= lo && c.depth_m < hi).collect());
    }
    let mut classes: Vec<&str> = cases.iter().map(|c| c.class.as_str()).collect();
    classes.sort();
    classes.dedup();
    for k in &classes {
        out += &row(&format!("class {k}"), cases.iter().filter(|c| c.class == *k).collect());
    }
    for m in [CentreMethod::TopFace, CentreMethod::Cylinder, CentreMethod::Prism, CentreMethod::Flat] {
        out += &row(&format!("method {}", m.as_str()), cases.iter().filter(|c| c.result.as_ref().is_ok_and(|r| r.method == m)).collect());
    }
    let mut reasons: Vec<String> = cases.iter().filter_map(|c| c.result.as_ref().err().map(|e| e.split(':').next().unwrap_or(e).to_string())).collect();
    reasons.sort();
    for r in reasons.iter().fold(Vec::<(String, usize)>::new(), |mut acc, r| {
        match acc.last_mut() {
            Some((k, n)) if k == r => *n += 1,
            _ => acc.push((r.clone(), 1)),
        }
        acc
    }) {
        out += &format!("failed: {} × {}\n", r.1, r.0);
    }
    let mut worst: Vec<&Case> = cases.iter().filter(|c| c.result.is_ok()).collect();
    let err = |c: &Case| c.result.as_ref().map_or(0.0, |r| r.error_m);
    worst.sort_by(|a, b| err(b).total_cmp(&err(a)));
    for c in worst.iter().take(5) {
        if let Ok(r) = &c.result {
            let height = r.height_m.map_or("-".into(), |h| format!("{:.0} mm", h * 1e3));
            out += &format!(
                "worst: view {} {} at {:.2} m, {:.0} % visible, {} {:.1} mm, spill {:.2}, height {height}\n",
                c.view,
                c.class,
                c.depth_m,
                c.visible * 100.0,
                r.method.as_str(),
                r.error_m * 1e3,
                r.spill
            );
        }
    }
    // What an occluder taken for the object looks like: its surface spills
    // out of the box. The spill of the well located against the far off.
    let spills = |good: bool| -> Vec<f64> { cases.iter().filter_map(|c| c.result.as_ref().ok()).filter(|r| (r.error_m <= 0.02) == good).map(|r| r.spill).collect() };
    let (good, bad) = (spills(true), spills(false));
    let q = |v: &[f64], p: f64| if v.is_empty() { "-".to_string() } else { format!("{:.2}", percentile(v, p)) };
    out += &format!(
        "spill (surface share outside the box): within 20 mm n {} p50 {} p99 {} max {}; beyond 20 mm n {} p50 {} min {}\n",
        good.len(),
        q(&good, 0.5),
        q(&good, 0.99),
        q(&good, 1.0),
        bad.len(),
        q(&bad, 0.5),
        q(&bad, 0.0)
    );
    // How high each class's well located surfaces rise over their support
    // (the catalog's `max_height_m` must stay above it).
    let heights: Vec<String> = classes
        .iter()
        .filter_map(|k| {
            let h: Vec<f64> = cases.iter().filter(|c| c.class == *k).filter_map(|c| c.result.as_ref().ok()).filter(|r| r.error_m <= 0.02).filter_map(|r| r.height_m).collect();
            (!h.is_empty()).then(|| format!("{k} {:.0}", percentile(&h, 1.0) * 1e3))
        })
        .collect();
    out += &format!("highest surface over the support within 20 mm, mm: {}\n", heights.join(", "));
    let t: Vec<f64> = cases.iter().map(|c| c.micros as f64 / 1e3).collect();
    out += &format!("localize time per object: p50 {:.2} ms, p95 {:.2} ms\n", percentile(&t, 0.5), percentile(&t, 0.95));
    out
}
