//! Writing simulated sessions to folders: a scenario rendered frame by
//! frame (the recorded-session layout the replay sources read), and
//! Ultralytics-YOLO training sets for the pictogram and object detectors.

use crate::SimError;
use std::io::Write;
use std::path::{Path, PathBuf};

use rand::seq::{IndexedRandom, SliceRandom};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::camera::{Camera, P3, look_at};
use super::render::{ColorEffects, develop, raycast};
use super::rig;
use super::scenario::Scenario;
use super::spec::{Lighting, ObjectLibrary, PictogramPlacement, Placement, SceneSpec};
use super::texture::{PatternKind, TextureSpec};
use super::truth::{FrameTruth, frame_truth};
use super::world::{BuildOptions, World};
use crate::seeds::SeedRange;
use eyerac::catalog::Catalog;

fn mkdir(p: &Path) -> Result<(), SimError> {
    std::fs::create_dir_all(p).map_err(SimError::io(p))
}

pub fn write_png_bgr(path: &Path, width: u32, height: u32, bgr: &[u8]) -> Result<(), SimError> {
    use opencv::core::Vector;
    let m = eyerac::cvmat::view(bgr, width, height, 3)?;
    let ok = opencv::imgcodecs::imwrite(path.to_str().ok_or_else(|| SimError::invalid(path.display(), "not UTF-8"))?, &m, &Vector::new())?;
    if ok { Ok(()) } else { Err(SimError::invalid(path.display(), "cannot write")) }
}

pub fn write_png_u16(path: &Path, width: u32, height: u32, data: &[u16]) -> Result<(), SimError> {
    use opencv::core::{Mat, Vector};
    let m = Mat::new_rows_cols_with_data(height as i32, width as i32, data)?;
    let ok = opencv::imgcodecs::imwrite(path.to_str().ok_or_else(|| SimError::invalid(path.display(), "not UTF-8"))?, &m, &Vector::new())?;
    if ok { Ok(()) } else { Err(SimError::invalid(path.display(), "cannot write")) }
}

/// A JSON-lines file being written; its errors name it.
struct JsonLines {
    path: PathBuf,
    file: std::fs::File,
}

impl JsonLines {
    fn create(path: PathBuf) -> Result<Self, SimError> {
        let file = std::fs::File::create(&path).map_err(SimError::io(&path))?;
        Ok(Self { path, file })
    }

    fn write<T: serde::Serialize>(&mut self, v: &T) -> Result<(), SimError> {
        let line = serde_json::to_string(v).map_err(SimError::serialise(self.path.display()))?;
        writeln!(self.file, "{line}").map_err(SimError::io(&self.path))
    }
}

/// Renders `seconds` of a scenario into `out`:
/// `world/NNNNNN.png` + `world.jsonl` (truth incl. gaze), `gaze.jsonl`
/// (every gaze sample), `robot/color/`, `robot/depth/` (16-bit PNG, depth
/// units) + `robot.jsonl`, and `camera_info.json`.
pub fn render_session(s: &Scenario, out: &Path, seconds: f64, fps: f64, robot_fps: f64, gaze_hz: f64) -> Result<(u64, u64), SimError> {
    for d in ["world", "robot/color", "robot/depth"] {
        mkdir(&out.join(d))?;
    }
    let mut world_log = JsonLines::create(out.join("world.jsonl"))?;
    let mut n_world = 0;
    while (n_world as f64) / fps < seconds {
        let t = n_world as f64 / fps;
        let (bgr, truth) = s.render_user(n_world, t)?;
        write_png_bgr(&out.join(format!("world/{n_world:06}.png")), truth.width, truth.height, &bgr)?;
        world_log.write(&truth)?;
        n_world += 1;
    }
    let mut gaze_log = JsonLines::create(out.join("gaze.jsonl"))?;
    let mut k = 0u64;
    while (k as f64) / gaze_hz < seconds {
        let t = k as f64 / gaze_hz;
        if let Some((norm, conf, intended)) = s.gaze(t, k) {
            gaze_log.write(&serde_json::json!({"t": t, "norm": norm, "confidence": conf, "intended": intended}))?;
        }
        k += 1;
    }
    let mut robot_log = JsonLines::create(out.join("robot.jsonl"))?;
    let mut n_robot = 0;
    while (n_robot as f64) / robot_fps < seconds {
        let t = n_robot as f64 / robot_fps;
        let f = s.render_robot(n_robot, t)?;
        let (c, d) = (&s.rgbd.color, &s.rgbd.depth);
        write_png_bgr(&out.join(format!("robot/color/{n_robot:06}.png")), c.width, c.height, &f.color_bgr)?;
        write_png_u16(&out.join(format!("robot/depth/{n_robot:06}.png")), d.width, d.height, &f.depth)?;
        robot_log.write(&f.truth)?;
        n_robot += 1;
    }
    let info = s.camera_info(0.0);
    let json = eyerac::session::camera_info_json(&info);
    let info = out.join("camera_info.json");
    std::fs::write(&info, serde_json::to_string_pretty(&json).map_err(SimError::serialise("camera_info.json"))?).map_err(SimError::io(&info))?;
    Ok((n_world, n_robot))
}

/// Which detector a training set is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DatasetKind {
    /// Task pictograms on the user's head-camera image.
    Pictograms,
    /// Objects on the robot's colour image.
    Objects,
}

/// Minimum visible share for a box to be labelled: heavier occlusion is
/// left unlabelled rather than taught as a full object.
const MIN_VISIBLE_PICTOGRAM: f64 = 0.5;
const MIN_VISIBLE_OBJECT: f64 = 0.3;
const MIN_BOX_PX: u32 = 6;

/// A random tabletop: room, table and lighting from one of `templates`,
/// 3–7 objects from the library placed without overlap, pictograms on most.
pub fn random_scene(rng: &mut ChaCha8Rng, templates: &[SceneSpec], lib: &ObjectLibrary, catalog: &Catalog) -> SceneSpec {
    random_scene_with(rng, templates, lib, catalog, &[], 3..=7)
}

/// [`random_scene`], with the table, wall and posters dressed in `photos`
/// (the seed registry's pool for the scene's use) when any are given, or in
/// a seeded pattern: a table nobody trained or tuned on; `objects` of them.
pub fn random_scene_with(rng: &mut ChaCha8Rng, templates: &[SceneSpec], lib: &ObjectLibrary, catalog: &Catalog, photos: &[String], objects: std::ops::RangeInclusive<usize>) -> SceneSpec {
    let mut s = templates.choose(rng).expect("at least one template").clone();
    let l = s.lighting;
    s.lighting = Lighting {
        ambient: l.ambient * rng.random_range(0.6..1.3),
        diffuse: l.diffuse * rng.random_range(0.5..1.4),
        direction: [rng.random_range(-0.8..0.8), rng.random_range(-0.8..0.8), -1.0],
        gain: rng.random_range(0.7..1.3),
    };
    if !photos.is_empty() {
        dress(rng, &mut s, photos);
    }
    let types: Vec<&String> = lib.types.keys().collect();
    let tasks: Vec<&str> = catalog.tasks.iter().map(|t| t.name.as_str()).collect();
    let n = rng.random_range(objects);
    let mut objects: Vec<Placement> = Vec::new();
    let (cx, cy) = (s.table.centre[0], s.table.centre[1]);
    let (hx, hy) = (s.table.size[0] / 2.0 - 0.08, s.table.size[1] / 2.0 - 0.08);
    let mut tries = 0;
    while objects.len() < n && tries < 200 {
        tries += 1;
        let at = [cx + rng.random_range(-hx..hx) * 0.8, cy + rng.random_range(-hy..hy) * 0.8];
        if objects.iter().any(|o| (o.at[0] - at[0]).hypot(o.at[1] - at[1]) < 0.16) {
            continue;
        }
        let kind = (*types.choose(rng).expect("library has types")).clone();
        let pictogram = rng.random_bool(0.8).then(|| PictogramPlacement {
            task: tasks.choose(rng).expect("catalog has tasks").to_string(),
            size: rng.random_range(0.04..0.07),
            facing_deg: 180.0 + rng.random_range(-35.0..35.0),
            height: None,
            tilt_deg: rng.random_range(0.0..20.0),
        });
        objects.push(Placement { id: format!("o{}", objects.len()), kind, at, yaw_deg: rng.random_range(-30.0..30.0), pictogram });
    }
    s.objects = objects;
    s
}

/// New surfaces for a template's table, wall, floor and posters.
fn dress(rng: &mut ChaCha8Rng, s: &mut SceneSpec, photos: &[String]) {
    let photo = |rng: &mut ChaCha8Rng| TextureSpec::Photo { file: photos.choose(rng).expect("non-empty").clone(), crop: None };
    let pattern = |rng: &mut ChaCha8Rng| {
        let kinds = [PatternKind::Wood, PatternKind::Speckle, PatternKind::Checks, PatternKind::Stripes];
        let mut colour = || [rng.random_range(20..250u8), rng.random_range(20..250u8), rng.random_range(20..250u8)];
        let (base, accent) = (colour(), colour());
        TextureSpec::Pattern { kind: *kinds.choose(rng).expect("non-empty"), base, accent, text: None, seed: rng.random() }
    };
    s.table.texture = if rng.random_bool(0.5) { photo(rng) } else { pattern(rng) };
    let r = rng.random_range(2.0..10.0);
    s.table.repeat = [r, r * s.table.size[1] / s.table.size[0]];
    s.room.wall = if rng.random_bool(0.6) { photo(rng) } else { pattern(rng) };
    s.room.floor = pattern(rng);
    for p in &mut s.room.posters {
        p.texture = photo(rng);
    }
}

/// Which seeds, how many frames and which crops a data set is written from.
#[derive(Debug, Clone)]
pub struct ExportPlan {
    pub kind: DatasetKind,
    /// Output split folder: `train`, `val` (or `test`).
    pub split: String,
    /// Registry name of the seed range (for messages) and the range.
    pub range_name: String,
    pub range: SeedRange,
    /// Frames `first_frame..first_frame + frames` of the range: a set is
    /// extended, or an interrupted export resumed, without rewriting it.
    pub first_frame: u64,
    pub frames: u64,
    /// Pictograms: crops of this side around a simulated gaze point instead
    /// of whole frames (the operator's region of interest).
    pub roi_px: Option<u32>,
    /// Photographs the scenes' surfaces are drawn from (registry pool).
    pub photos: Vec<String>,
}

/// A frame's scene and the camera looking at it, from one seed: the same
/// seed always gives the same view (the export and the detector's
/// evaluation share it).
pub struct SampledView {
    pub scene: SceneSpec,
    pub world: World,
    pub camera: Camera,
    pub rng: ChaCha8Rng,
}

/// The view a data-set frame or test frame shows: a random tabletop seen
/// from the user's or the robot's side, 0.4–1.2 m away, 25–60° down.
pub fn sample_view(seed: u64, kind: DatasetKind, templates: &[SceneSpec], lib: &ObjectLibrary, catalog: &Catalog, icons_dir: &Path, photos: &[String]) -> Result<SampledView, SimError> {
    if templates.is_empty() || lib.types.is_empty() {
        return Err(SimError::invalid("a view", "needs at least one scene template and one object type"));
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let scene = random_scene_with(&mut rng, templates, lib, catalog, photos, 3..=7);
    let world = World::build(&scene, lib, catalog, icons_dir, &BuildOptions::default())?;
    let target = P3::new(scene.table.centre[0] + rng.random_range(-0.25..0.25), scene.table.centre[1] + rng.random_range(-0.25..0.25), rng.random_range(0.0..0.08));
    let dist = rng.random_range(0.4..1.2);
    let az = (180.0f64 + rng.random_range(-40.0..40.0)).to_radians();
    let el = rng.random_range(25.0f64..60.0).to_radians();
    let eye = target + nalgebra::Vector3::new(az.cos() * el.cos(), az.sin() * el.cos(), el.sin()) * dist;
    let roll = nalgebra::UnitQuaternion::from_euler_angles(0.0, 0.0, rng.random_range(-0.2..0.2));
    let intr = match kind {
        DatasetKind::Pictograms => rig::pupil_core_world(),
        DatasetKind::Objects => rig::d455("d455-640x480")?.color,
    };
    let camera = Camera::new(intr, look_at(eye, target) * roll);
    Ok(SampledView { scene, world, camera, rng })
}

/// Renders a sampled view: BGR pixels at the camera's full resolution and
/// the truth in its pixels. Head-camera frames are rendered at half scale
/// and scaled up half the time, as the embedded default sends them.
pub fn render_view(v: &mut SampledView, kind: DatasetKind, seed: u64) -> Result<(Vec<u8>, FrameTruth), SimError> {
    let full = v.camera.clone();
    let half = kind == DatasetKind::Pictograms && v.rng.random_bool(0.5);
    let cam = if half { full.scaled(0.5) } else { full.clone() };
    let r = raycast(&v.world, &cam, true);
    let blur = if kind == DatasetKind::Pictograms { v.rng.random_range(0.0..7.0) } else { v.rng.random_range(0.0..1.5) };
    let dir = v.rng.random_range(0.0..std::f64::consts::TAU);
    let k = if half { 0.5 } else { 1.0 };
    let fx = ColorEffects { optics_sigma: v.rng.random_range(0.4..1.4) * k, motion_px: [blur * dir.cos() * k, blur * dir.sin() * k], noise: v.rng.random_range(1.0..5.0) };
    let mut bgr = develop(&r, &fx, seed.wrapping_mul(0x51_7CC1))?;
    let mut truth = frame_truth(&v.world, &cam, &r, "train", seed, 0.0);
    if half {
        bgr = super::scenario::upscale(&bgr, &cam.intrinsics, &full.intrinsics)?;
        truth.scale_to(&full, &v.world, 2.0);
    }
    Ok((bgr, truth))
}

/// Where simulated gaze lands on a pictogram: its centre, moved by an
/// accuracy error of up to 2.5° (Pupil Core's is 1.5–2.5° in use) and, a
/// third of the time, by up to 35 % of the crop, so pictograms are also
/// learnt cut by the crop's edge.
pub fn gaze_near(rng: &mut ChaCha8Rng, b: [u32; 4], fx: f64, roi_px: u32) -> [f64; 2] {
    let (cx, cy) = (b[0] as f64 + b[2] as f64 / 2.0, b[1] as f64 + b[3] as f64 / 2.0);
    let ang = rng.random_range(0.0..std::f64::consts::TAU);
    let err_px = rng.random_range(0.0..2.5f64).to_radians().tan() * fx;
    let mut p = [cx + err_px * ang.cos(), cy + err_px * ang.sin()];
    if rng.random_bool(1.0 / 3.0) {
        let m = 0.35 * roi_px as f64;
        p[0] += rng.random_range(-m..m);
        p[1] += rng.random_range(-m..m);
    }
    p
}

/// The labels of a crop: boxes that keep at least half their area inside
/// it, clipped, in crop pixels; pictograms cut more than that are left
/// unlabelled rather than taught as whole.
pub fn crop_labels(labels: &[(u32, String, [u32; 4])], roi: [u32; 4]) -> Vec<(u32, [u32; 4])> {
    let mut out = Vec::new();
    for (c, _, b) in labels {
        let x0 = b[0].max(roi[0]);
        let y0 = b[1].max(roi[1]);
        let x1 = (b[0] + b[2]).min(roi[0] + roi[2]);
        let y1 = (b[1] + b[3]).min(roi[1] + roi[3]);
        if x1 <= x0 || y1 <= y0 {
            continue;
        }
        let kept = ((x1 - x0) as u64 * (y1 - y0) as u64) as f64 / (b[2] as u64 * b[3] as u64).max(1) as f64;
        if kept >= 0.5 && x1 - x0 >= MIN_BOX_PX && y1 - y0 >= MIN_BOX_PX {
            out.push((*c, [x0 - roi[0], y0 - roi[1], x1 - x0, y1 - y0]));
        }
    }
    out
}

/// A crop of a BGR frame.
pub fn crop_bgr(bgr: &[u8], width: u32, roi: [u32; 4]) -> Vec<u8> {
    let mut out = Vec::with_capacity((roi[2] * roi[3] * 3) as usize);
    for y in roi[1]..roi[1] + roi[3] {
        let row = (y * width + roi[0]) as usize * 3;
        out.extend_from_slice(&bgr[row..row + roi[2] as usize * 3]);
    }
    out
}

fn label_lines(boxes: &[(u32, [u32; 4])], w: u32, h: u32) -> String {
    let (w, h) = (w as f64, h as f64);
    boxes.iter().map(|(c, b)| format!("{c} {:.6} {:.6} {:.6} {:.6}\n", (b[0] as f64 + b[2] as f64 / 2.0) / w, (b[1] as f64 + b[3] as f64 / 2.0) / h, b[2] as f64 / w, b[3] as f64 / h)).collect()
}

/// Writes frames of an Ultralytics YOLO data set (`images/<split>`,
/// `labels/<split>`, `data.yaml`); files are named by seed, so a second
/// call with later frames extends the set. With a region of interest each
/// pictogram frame gives up to two crops around simulated gaze on its
/// pictograms and, every other frame, one crop away from them all (a
/// negative). Returns (images written, boxes labelled).
pub fn export_yolo(out: &Path, plan: &ExportPlan, templates: &[SceneSpec], lib: &ObjectLibrary, catalog: &Catalog, icons_dir: &Path) -> Result<(usize, usize), SimError> {
    for d in ["images", "labels"] {
        mkdir(&out.join(d).join(&plan.split))?;
    }
    if plan.roi_px.is_some() && plan.kind != DatasetKind::Pictograms {
        return Err(SimError::invalid("a region of interest", "is for the pictogram detector only"));
    }
    let (mut images, mut boxes) = (0, 0);
    let prefix = format!("{:?}", plan.kind).to_lowercase();
    let mut write = |name: String, bgr: &[u8], w: u32, h: u32, labels: &[(u32, [u32; 4])]| -> Result<(), SimError> {
        write_png_bgr(&out.join(format!("images/{}/{name}.png", plan.split)), w, h, bgr)?;
        let labels_file = out.join(format!("labels/{}/{name}.txt", plan.split));
        std::fs::write(&labels_file, label_lines(labels, w, h)).map_err(SimError::io(&labels_file))?;
        images += 1;
        boxes += labels.len();
        Ok(())
    };
    for i in plan.first_frame..plan.first_frame + plan.frames {
        let seed = plan.range.seed(&plan.range_name, i)?;
        let mut v = sample_view(seed, plan.kind, templates, lib, catalog, icons_dir, &plan.photos)?;
        let (bgr, truth) = render_view(&mut v, plan.kind, seed)?;
        let labels = labelled(&truth, plan.kind);
        let Some(side) = plan.roi_px else {
            let all: Vec<(u32, [u32; 4])> = labels.iter().map(|(c, _, b)| (*c, *b)).collect();
            write(format!("{prefix}-{seed}"), &bgr, truth.width, truth.height, &all)?;
            continue;
        };
        let fx = v.camera.intrinsics.fx;
        let mut order: Vec<usize> = (0..labels.len()).collect();
        order.shuffle(&mut v.rng);
        let mut centres: Vec<[f64; 2]> = order.iter().take(2).map(|&k| gaze_near(&mut v.rng, labels[k].2, fx, side)).collect();
        if i % 2 == 0 {
            // A negative: the first of ten random points whose crop holds no pictogram at all.
            let clear = |p: [f64; 2]| {
                let r = eyerac::detector::roi_window(p, side, truth.width, truth.height);
                r.is_some_and(|r| truth.pictograms.iter().filter_map(|t| t.bbox).all(|b| !overlaps(b, r)))
            };
            let (w, h) = (truth.width as f64, truth.height as f64);
            if let Some(p) = (0..10).map(|_| [v.rng.random_range(0.0..w), v.rng.random_range(0.0..h)]).find(|p| clear(*p)) {
                centres.push(p);
            }
        }
        for (k, c) in centres.into_iter().enumerate() {
            let Some(roi) = eyerac::detector::roi_window(c, side, truth.width, truth.height) else { continue };
            write(format!("{prefix}-{seed}-{k}"), &crop_bgr(&bgr, truth.width, roi), roi[2], roi[3], &crop_labels(&labels, roi))?;
        }
    }
    let names: Vec<String> = match plan.kind {
        DatasetKind::Pictograms => catalog.pictogram_classes(),
        DatasetKind::Objects => lib.classes.clone(),
    };
    // An absolute path: Ultralytics resolves a relative one against its working directory.
    let root = out.canonicalize().map_err(SimError::io(out))?;
    let mut yaml = format!("# Written by eyerac-scene export-yolo; classes from config/tasks.yml or scenes/objects.yml.\npath: {}\ntrain: images/train\nval: images/val\nnames:\n", root.display());
    for (i, n) in names.iter().enumerate() {
        yaml += &format!("  {i}: {n}\n");
    }
    let data_yaml = out.join("data.yaml");
    std::fs::write(&data_yaml, yaml).map_err(SimError::io(&data_yaml))?;
    Ok((images, boxes))
}

fn overlaps(a: [u32; 4], b: [u32; 4]) -> bool {
    a[0] < b[0] + b[2] && b[0] < a[0] + a[2] && a[1] < b[1] + b[3] && b[1] < a[1] + a[3]
}

/// What a detector trained on these sets should find in a frame: class
/// id, class name (task name for pictograms) and box of each labelled
/// pictogram or object. The training labels and the simulated detector
/// (`scene::detector`) both come from here.
pub fn labelled(t: &FrameTruth, kind: DatasetKind) -> Vec<(u32, String, [u32; 4])> {
    let keep = |b: &Option<[u32; 4]>, vis: f64, min: f64| b.filter(|b| vis >= min && b[2] >= MIN_BOX_PX && b[3] >= MIN_BOX_PX);
    match kind {
        DatasetKind::Pictograms => t.pictograms.iter().filter_map(|p| keep(&p.bbox, p.visible_fraction, MIN_VISIBLE_PICTOGRAM).map(|b| (p.class_id, p.task.clone(), b))).collect(),
        DatasetKind::Objects => t.objects.iter().filter_map(|o| keep(&o.bbox, o.visible_fraction, MIN_VISIBLE_OBJECT).map(|b| (o.class_id, o.class.clone(), b))).collect(),
    }
}

/// YOLO label lines (`class cx cy w h`, normalized) of one frame's truth.
pub fn yolo_labels(t: &FrameTruth, kind: DatasetKind) -> Vec<String> {
    let (w, h) = (t.width as f64, t.height as f64);
    let line = |c: u32, b: [u32; 4]| format!("{c} {:.6} {:.6} {:.6} {:.6}\n", (b[0] as f64 + b[2] as f64 / 2.0) / w, (b[1] as f64 + b[3] as f64 / 2.0) / h, b[2] as f64 / w, b[3] as f64 / h);
    labelled(t, kind).into_iter().map(|(c, _, b)| line(c, b)).collect()
}
