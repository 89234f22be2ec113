//! Writing simulated sessions to folders: a scenario rendered frame by
//! frame (the recorded-session layout the replay sources read), and
//! Ultralytics-YOLO training sets for the pictogram and object detectors.

use std::io::Write;
use std::path::Path;

use rand::seq::IndexedRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::camera::{Camera, P3, look_at};
use super::render::{ColorEffects, develop, raycast};
use super::rig;
use super::scenario::Scenario;
use super::spec::{Lighting, ObjectLibrary, PictogramPlacement, Placement, SceneSpec};
use super::truth::{FrameTruth, frame_truth};
use super::world::{BuildOptions, World};
use crate::catalog::Catalog;

fn mkdir(p: &Path) -> Result<(), String> {
    std::fs::create_dir_all(p).map_err(|e| format!("{}: {e}", p.display()))
}

pub fn write_png_bgr(path: &Path, width: u32, height: u32, bgr: &[u8]) -> Result<(), String> {
    use opencv::core::Vector;
    let m = crate::cvmat::view(bgr, width, height, 3)?;
    let ok = opencv::imgcodecs::imwrite(path.to_str().ok_or("path not UTF-8")?, &m, &Vector::new()).map_err(|e| e.message)?;
    if ok { Ok(()) } else { Err(format!("{}: cannot write", path.display())) }
}

pub fn write_png_u16(path: &Path, width: u32, height: u32, data: &[u16]) -> Result<(), String> {
    use opencv::core::{Mat, Vector};
    let m = Mat::new_rows_cols_with_data(height as i32, width as i32, data).map_err(|e| e.message)?;
    let ok = opencv::imgcodecs::imwrite(path.to_str().ok_or("path not UTF-8")?, &m, &Vector::new()).map_err(|e| e.message)?;
    if ok { Ok(()) } else { Err(format!("{}: cannot write", path.display())) }
}

fn jsonl<T: serde::Serialize>(f: &mut std::fs::File, v: &T) -> Result<(), String> {
    let line = serde_json::to_string(v).map_err(|e| e.to_string())?;
    writeln!(f, "{line}").map_err(|e| e.to_string())
}

fn create(p: &Path) -> Result<std::fs::File, String> {
    std::fs::File::create(p).map_err(|e| format!("{}: {e}", p.display()))
}

/// Renders `seconds` of a scenario into `out`:
/// `world/NNNNNN.png` + `world.jsonl` (truth incl. gaze), `gaze.jsonl`
/// (every gaze sample), `robot/color/`, `robot/depth/` (16-bit PNG, depth
/// units) + `robot.jsonl`, and `camera_info.json`.
pub fn render_session(s: &Scenario, out: &Path, seconds: f64, fps: f64, robot_fps: f64, gaze_hz: f64) -> Result<(u64, u64), String> {
    for d in ["world", "robot/color", "robot/depth"] {
        mkdir(&out.join(d))?;
    }
    let mut world_log = create(&out.join("world.jsonl"))?;
    let mut n_world = 0;
    while (n_world as f64) / fps < seconds {
        let t = n_world as f64 / fps;
        let (bgr, truth) = s.render_user(n_world, t)?;
        write_png_bgr(&out.join(format!("world/{n_world:06}.png")), truth.width, truth.height, &bgr)?;
        jsonl(&mut world_log, &truth)?;
        n_world += 1;
    }
    let mut gaze_log = create(&out.join("gaze.jsonl"))?;
    let mut k = 0u64;
    while (k as f64) / gaze_hz < seconds {
        let t = k as f64 / gaze_hz;
        if let Some((norm, conf, intended)) = s.gaze(t, k) {
            jsonl(&mut gaze_log, &serde_json::json!({"t": t, "norm": norm, "confidence": conf, "intended": intended}))?;
        }
        k += 1;
    }
    let mut robot_log = create(&out.join("robot.jsonl"))?;
    let mut n_robot = 0;
    while (n_robot as f64) / robot_fps < seconds {
        let t = n_robot as f64 / robot_fps;
        let f = s.render_robot(n_robot, t)?;
        let (c, d) = (&s.rgbd.color, &s.rgbd.depth);
        write_png_bgr(&out.join(format!("robot/color/{n_robot:06}.png")), c.width, c.height, &f.color_bgr)?;
        write_png_u16(&out.join(format!("robot/depth/{n_robot:06}.png")), d.width, d.height, &f.depth)?;
        jsonl(&mut robot_log, &f.truth)?;
        n_robot += 1;
    }
    let info = s.camera_info(0.0);
    let json = crate::session::camera_info_json(&info);
    std::fs::write(out.join("camera_info.json"), serde_json::to_string_pretty(&json).map_err(|e| e.to_string())?).map_err(|e| e.to_string())?;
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
    let mut s = templates.choose(rng).expect("at least one template").clone();
    let l = s.lighting;
    s.lighting = Lighting {
        ambient: l.ambient * rng.random_range(0.6..1.3),
        diffuse: l.diffuse * rng.random_range(0.5..1.4),
        direction: [rng.random_range(-0.8..0.8), rng.random_range(-0.8..0.8), -1.0],
        gain: rng.random_range(0.7..1.3),
    };
    let types: Vec<&String> = lib.types.keys().collect();
    let tasks: Vec<&str> = catalog.tasks.iter().map(|t| t.name.as_str()).collect();
    let n = rng.random_range(3..=7);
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

/// Writes an Ultralytics YOLO dataset (`images/{train,val}`, `labels/…`,
/// `data.yaml`) of `count` images; returns the number of boxes labelled.
pub fn export_yolo(
    out: &Path,
    kind: DatasetKind,
    count: usize,
    val_share: f64,
    seed: u64,
    templates: &[SceneSpec],
    lib: &ObjectLibrary,
    catalog: &Catalog,
    icons_dir: &Path,
) -> Result<usize, String> {
    if templates.is_empty() || lib.types.is_empty() {
        return Err("a training set needs at least one scene template and one object type".into());
    }
    for d in ["images/train", "images/val", "labels/train", "labels/val"] {
        mkdir(&out.join(d))?;
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut boxes = 0;
    let rgbd = rig::d455("d455-640x480")?;
    let n_val = ((count as f64) * val_share).round() as usize;
    for i in 0..count {
        let scene = random_scene(&mut rng, templates, lib, catalog);
        let world = World::build(&scene, lib, catalog, icons_dir, &BuildOptions::default())?;
        let target = P3::new(
            scene.table.centre[0] + rng.random_range(-0.25..0.25),
            scene.table.centre[1] + rng.random_range(-0.25..0.25),
            rng.random_range(0.0..0.08),
        );
        // Viewpoints from the user's and the robot's side of the table, 0.4–1.2 m away.
        let dist = rng.random_range(0.45..1.1);
        let az = (180.0f64 + rng.random_range(-40.0..40.0)).to_radians();
        let el = rng.random_range(25.0f64..60.0).to_radians();
        let eye = target + nalgebra::Vector3::new(az.cos() * el.cos(), az.sin() * el.cos(), el.sin()) * dist;
        let roll = nalgebra::UnitQuaternion::from_euler_angles(0.0, 0.0, rng.random_range(-0.2..0.2));
        let intr = match kind {
            DatasetKind::Pictograms => rig::pupil_core_world(),
            DatasetKind::Objects => rgbd.color.clone(),
        };
        let cam = Camera::new(intr, look_at(eye, target) * roll);
        let r = raycast(&world, &cam, true);
        let blur = if kind == DatasetKind::Pictograms { rng.random_range(0.0..7.0) } else { rng.random_range(0.0..1.5) };
        let dir = rng.random_range(0.0..std::f64::consts::TAU);
        let fx = ColorEffects { optics_sigma: rng.random_range(0.4..1.4), motion_px: [blur * dir.cos(), blur * dir.sin()], noise: rng.random_range(1.0..5.0) };
        let bgr = develop(&r, &fx, seed ^ (i as u64).wrapping_mul(0x51_7CC1))?;
        let truth = frame_truth(&world, &cam, &r, "train", i as u64, 0.0);
        let split = if i < n_val { "val" } else { "train" };
        let name = format!("{:?}-{seed}-{i:05}", kind).to_lowercase();
        write_png_bgr(&out.join(format!("images/{split}/{name}.png")), truth.width, truth.height, &bgr)?;
        let labels = yolo_labels(&truth, kind);
        boxes += labels.len();
        std::fs::write(out.join(format!("labels/{split}/{name}.txt")), labels.join("")).map_err(|e| e.to_string())?;
    }
    let names: Vec<String> = match kind {
        DatasetKind::Pictograms => catalog.pictogram_classes(),
        DatasetKind::Objects => lib.classes.clone(),
    };
    // An absolute path: Ultralytics resolves a relative one against its working directory.
    let root = out.canonicalize().map_err(|e| format!("{}: {e}", out.display()))?;
    let mut yaml = format!("# Written by eyerac-scene export-yolo; classes from config/tasks.yml or scenes/objects.yml.\npath: {}\ntrain: images/train\nval: images/val\nnames:\n", root.display());
    for (i, n) in names.iter().enumerate() {
        yaml += &format!("  {i}: {n}\n");
    }
    std::fs::write(out.join("data.yaml"), yaml).map_err(|e| e.to_string())?;
    Ok(boxes)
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
    let line = |c: u32, b: [u32; 4]| {
        format!("{c} {:.6} {:.6} {:.6} {:.6}\n", (b[0] as f64 + b[2] as f64 / 2.0) / w, (b[1] as f64 + b[3] as f64 / 2.0) / h, b[2] as f64 / w, b[3] as f64 / h)
    };
    labelled(t, kind).into_iter().map(|(c, _, b)| line(c, b)).collect()
}
