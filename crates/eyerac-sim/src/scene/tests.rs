//! The two views agree with the 3D ground truth, deterministically.

use std::path::{Path, PathBuf};

use super::render::raycast;
use super::scenario::Scenario;
use super::world::Owner;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").canonicalize().unwrap()
}

fn su(name: &str) -> Scenario {
    Scenario::load(&repo().join(format!("scenarios/{name}.yml")), &repo()).unwrap()
}

/// A pictogram's 3D corners project inside (within 1 px) its rendered box.
fn corners_inside(truth: &super::truth::FrameTruth, camera: &str) -> usize {
    let mut checked = 0;
    for p in &truth.pictograms {
        if !(p.fully_in_view && p.visible_fraction > 0.98) {
            continue; // occluded or cut by the image edge: the box is rightly smaller
        }
        let b = p.bbox.unwrap();
        for c in p.corners_px.unwrap() {
            assert!(
                c[0] >= b[0] as f64 - 1.0 && c[0] <= (b[0] + b[2]) as f64 + 1.0 && c[1] >= b[1] as f64 - 1.0 && c[1] <= (b[1] + b[3]) as f64 + 1.0,
                "{camera}: {} corner {c:?} outside box {b:?}",
                p.object_id
            );
        }
        // And the box is no bigger than the corners' hull (1 px slack).
        let xs = p.corners_px.unwrap().map(|c| c[0]);
        let ys = p.corners_px.unwrap().map(|c| c[1]);
        let min = |v: [f64; 4]| v.iter().cloned().fold(f64::INFINITY, f64::min);
        let max = |v: [f64; 4]| v.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        assert!(b[0] as f64 >= min(xs) - 1.0 && (b[0] + b[2]) as f64 <= max(xs) + 1.0, "{camera}: {} box wider than its card", p.object_id);
        assert!(b[1] as f64 >= min(ys) - 1.0 && (b[1] + b[3]) as f64 <= max(ys) + 1.0, "{camera}: {} box taller than its card", p.object_id);
        checked += 1;
    }
    checked
}

#[test]
fn pictogram_corners_project_inside_their_boxes_in_both_cameras() {
    let s = su("su1");
    let (_, user) = s.render_user(0, 0.5).unwrap();
    let robot = s.render_robot(0, 0.0).unwrap();
    assert_eq!(corners_inside(&user, "world"), 3, "all three SU1 cards checked in the user's view");
    assert_eq!(corners_inside(&robot.truth, "robot"), 3, "all three SU1 cards checked in the robot's view");
    // Same objects, same 3D positions in both views (one scene).
    for (a, b) in user.objects.iter().zip(&robot.truth.objects) {
        assert_eq!((a.id.as_str(), a.position), (b.id.as_str(), b.position));
    }
}

#[test]
fn depth_at_object_pixels_is_its_distance_within_the_noise_model() {
    let s = su("su1");
    let f = s.render_robot(3, 0.2).unwrap();
    let cam = s.robot_depth_camera();
    let truth = s.robot_true_depth();
    let w = s.rgbd.depth.width as usize;
    let mut checked = 0;
    let mut within_3sigma = 0;
    let mut holes = 0;
    for (k, &id) in truth.ids.iter().enumerate() {
        if !matches!(Owner::from_code(id), Owner::Object(_)) {
            continue;
        }
        let d = f.depth[k];
        if d == 0 {
            holes += 1;
            continue;
        }
        // The ray through this pixel, at the measured depth, lands on the surface.
        let z_true = truth.z[k] as f64;
        let z = d as f64 * s.rgbd.depth_scale as f64;
        let sigma = s.rgbd.sigma_z(z_true);
        checked += 1;
        if (z - z_true).abs() <= 3.0 * sigma + 0.0005 {
            within_3sigma += 1;
        }
        assert!((z - z_true).abs() < 6.0 * sigma + 0.001, "pixel {k}: {z} vs {z_true}");
    }
    assert!(checked > 2000, "{checked} object pixels with depth");
    assert!(within_3sigma as f64 >= 0.99 * checked as f64, "{within_3sigma}/{checked} within 3σ");
    let hole_share = holes as f64 / (holes + checked) as f64;
    assert!(hole_share > 0.003 && hole_share < 0.25, "holes on objects: {hole_share}");
    // Independently: the depth camera's pixel at the cup's centre, deprojected
    // from its noise-free depth, lies on the cup's wall (radius 40 mm).
    let cup = s.robot_world.objects.iter().position(|o| o.id == "cup-1").unwrap();
    let c = s.robot_world.objects[cup].centre;
    let px = cam.project(&c).unwrap();
    let k = px[1] as usize * w + px[0] as usize;
    assert_eq!(Owner::from_code(truth.ids[k]), Owner::Object(cup));
    let ray = cam.ray(px[0].floor() + 0.5, px[1].floor() + 0.5);
    let p = cam.origin() + ray * truth.z[k] as f64;
    let r = (p.x - c.x).hypot(p.y - c.y);
    assert!((r - 0.040).abs() < 0.001, "deprojected point {r} m from the cup's axis");
}

#[test]
fn depth_has_holes_where_a_stereo_camera_has_them() {
    let s = su("su1");
    let f = s.render_robot(0, 0.0).unwrap();
    let r = s.robot_true_depth();
    let w = r.width;
    // Occlusion band: left of a foreground object's left edge, on the background.
    let mut band = 0;
    for y in 0..r.height {
        for x in 1..w {
            let (a, b) = (r.z[y * w + x - 1], r.z[y * w + x]);
            if a.is_finite() && b.is_finite() && a - b > 0.15 && f.depth[y * w + x - 1] == 0 {
                band += 1;
            }
        }
    }
    assert!(band > 20, "occlusion holes at {band} edges");
}

#[test]
fn rendering_is_deterministic_from_the_seed() {
    let s = su("su1");
    let (a, ta) = s.render_user(7, 1.3).unwrap();
    let (b, tb) = s.render_user(7, 1.3).unwrap();
    assert!(a == b && ta == tb);
    let r1 = s.render_robot(2, 0.1).unwrap();
    let r2 = s.render_robot(2, 0.1).unwrap();
    assert!(r1.color_bgr == r2.color_bgr && r1.depth == r2.depth);
    let r3 = s.render_robot(3, 0.1).unwrap();
    assert!(r1.depth != r3.depth, "each frame has its own sensor noise");
}

#[test]
fn a_closed_look_shuts_the_eyes_gaze_confidence_near_zero_and_only_then() {
    let s = su("eyes-closed");
    let at = |t: f64| s.gaze(t, (t * 120.0) as u64).unwrap();
    // drink card 0–2 s, away 2–2.6 s, closed 2.6–5.1 s.
    for t in [0.5, 1.9, 2.3, 5.3] {
        assert!(at(t).1 > 0.9, "open at {t}");
    }
    for t in [2.7, 4.0, 5.0] {
        let (_, confidence, intended) = at(t);
        assert_eq!((confidence, intended.as_str()), (crate::scene::scenario::CLOSED_EYES_CONFIDENCE, "closed"), "shut at {t}");
    }
}

#[test]
fn gaze_lands_on_the_intended_pictogram_within_tracker_accuracy() {
    let s = su("su1");
    let mut on_target = 0;
    let mut looks = 0;
    for i in 0..80u64 {
        let t = i as f64 * 0.1;
        let (_, truth) = s.render_user(i, t).unwrap();
        let g = truth.gaze.unwrap();
        if let Some(obj) = g.intended.strip_prefix("pictogram:") {
            looks += 1;
            let p = truth.pictograms.iter().find(|p| p.object_id == obj).unwrap();
            let b = p.bbox.unwrap();
            let (x, y) = (g.norm[0] * truth.width as f64, (1.0 - g.norm[1]) * truth.height as f64);
            // 0.55° bias ≈ 8 px on this camera: inside the box or just next to it.
            let margin = 15.0;
            if x > b[0] as f64 - margin && x < (b[0] + b[2]) as f64 + margin && y > b[1] as f64 - margin && y < (b[1] + b[3]) as f64 + margin {
                on_target += 1;
            }
        }
    }
    assert!(looks > 40, "{looks}");
    assert_eq!(on_target, looks, "gaze near the intended card on every sample");
}

#[test]
fn su_scenarios_differ_as_the_paper_says() {
    let (s1, s2, s31, s32) = (su("su1"), su("su2"), su("su3-1"), su("su3-2"));
    let tasks = |w: &super::world::World| w.pictograms.iter().map(|p| p.task.clone()).collect::<Vec<_>>();
    assert_eq!(tasks(&s1.user_world), ["drink", "place", "pick"]);
    assert_eq!(tasks(&s2.user_world), ["place", "place", "place"]);
    assert_eq!(tasks(&s2.robot_world), ["place", "place", "place"]);
    assert_eq!(s2.catalog.task("place").unwrap().objects, ["not-a-detector-class"]);
    // SU3: nothing the user looks at exists in the robot's scene.
    for s in [&s31, &s32] {
        for l in &s.spec.gaze.looks {
            if let Some(id) = l.target.split_once(':').map(|x| x.1) {
                assert!(s.robot_world.object_by_id(id).is_none(), "{id} must not be in the robot's scene");
            }
        }
    }
    assert_eq!(s31.robot_world.pictograms.len(), 3);
    assert!(s32.robot_world.pictograms.is_empty());
    // Robot objects within the localizer's working range.
    for s in [&s1, &s31] {
        let r = s.render_robot(0, 0.0).unwrap();
        for o in r.truth.objects.iter().filter(|o| o.bbox.is_some()) {
            assert!(o.depth_m > 0.35 && o.depth_m < 1.25, "{} at {} m", o.id, o.depth_m);
        }
    }
}

#[test]
fn a_pictogram_cut_by_the_image_edge_has_a_clamped_box() {
    let s = su("su1");
    let mut cam = s.head_camera(0.0);
    // Turn the head until the cup's card straddles the left image edge.
    let card = s.user_world.pictograms[0].centre;
    for step in 0..400 {
        let px = cam.project(&card).unwrap();
        if px[0] < 2.0 {
            break;
        }
        cam.pose *= nalgebra::UnitQuaternion::from_euler_angles(0.0, 0.002, 0.0);
        assert!(step < 399, "never reached the edge");
    }
    let r = raycast(&s.user_world, &cam, true);
    let t = super::truth::frame_truth(&s.user_world, &cam, &r, "world", 0, 0.0);
    let p = &t.pictograms[0];
    assert!(!p.fully_in_view, "truncated by the edge");
    let b = p.bbox.expect("half the card is visible");
    assert_eq!(b[0], 0, "box starts at the edge");
    let c = p.corners_px.unwrap();
    let full_w = c.iter().map(|q| q[0]).fold(f64::NEG_INFINITY, f64::max) - c.iter().map(|q| q[0]).fold(f64::INFINITY, f64::min);
    assert!((b[2] as f64) < 0.8 * full_w && b[2] > 3, "clamped box {b:?} of a card {full_w} px wide");
    // Visibility counts occlusion only: the in-image part is unoccluded.
    assert!(p.visible_fraction > 0.95, "{}", p.visible_fraction);
}

fn export_plan(kind: super::export::DatasetKind, split: &str, first_frame: u64, frames: u64, roi_px: Option<u32>) -> super::export::ExportPlan {
    let seeds = crate::seeds::SeedRegistry::load(&repo().join("config/seeds.yml")).unwrap();
    let range = seeds.range("detector-train").unwrap();
    super::export::ExportPlan { kind, split: split.into(), range_name: "detector-train".into(), range, first_frame, frames, roi_px, photos: seeds.photos_for(&range).to_vec() }
}

/// Every label line of a data set folder, checked to be a valid YOLO line;
/// (label files, lines).
fn yolo_lines(out: &std::path::Path, classes: usize) -> (usize, usize) {
    let (mut files, mut lines) = (0, 0);
    for split in ["train", "val"] {
        let Ok(dir) = std::fs::read_dir(out.join("labels").join(split)) else { continue };
        for e in dir {
            let p = e.unwrap().path();
            let img = out.join("images").join(split).join(p.with_extension("png").file_name().unwrap());
            assert!(img.is_file(), "{} has its image", p.display());
            files += 1;
            for l in std::fs::read_to_string(&p).unwrap().lines() {
                let v: Vec<f64> = l.split(' ').map(|x| x.parse().unwrap()).collect();
                assert_eq!(v.len(), 5);
                assert!((v[0] as usize) < classes && v[0].fract() == 0.0);
                assert!(v[1..].iter().all(|x| (0.0..=1.0).contains(x)), "{l}");
                assert!(v[1] - v[3] / 2.0 >= -1e-6 && v[1] + v[3] / 2.0 <= 1.0 + 1e-6, "{l}");
                lines += 1;
            }
        }
    }
    (files, lines)
}

#[test]
fn yolo_export_writes_valid_labels_for_both_detectors() {
    use super::export::{DatasetKind, export_yolo};
    use super::spec::{ObjectLibrary, SceneSpec};
    let root = repo();
    let lib = ObjectLibrary::load(&root.join("scenes/objects.yml")).unwrap();
    let cat = eyerac::catalog::Catalog::load(&root.join("config/tasks.yml")).unwrap();
    let templates = vec![SceneSpec::load(&root.join("scenes/kitchen-a.yml")).unwrap()];
    for (kind, classes) in [(DatasetKind::Pictograms, cat.tasks.len()), (DatasetKind::Objects, lib.classes.len())] {
        let out = std::env::temp_dir().join(format!("eyerac-yolo-{kind:?}-{}", std::process::id()));
        let (images, boxes) = export_yolo(&out, &export_plan(kind, "train", 0, 3, None), &templates, &lib, &cat, &root.join("assets/icons")).unwrap();
        let (_, more) = export_yolo(&out, &export_plan(kind, "val", 3, 1, None), &templates, &lib, &cat, &root.join("assets/icons")).unwrap();
        assert_eq!(images, 3);
        assert!(boxes + more >= 4, "{kind:?}: {boxes} boxes in 4 images");
        assert_eq!(yolo_lines(&out, classes), (4, boxes + more));
        let yaml = std::fs::read_to_string(out.join("data.yaml")).unwrap();
        assert!(yaml.contains(&format!("  {}: ", classes - 1)) && !yaml.contains(&format!("  {classes}: ")));
        std::fs::remove_dir_all(&out).unwrap();
    }
}

#[test]
fn pictogram_crops_are_native_squares_around_gaze_with_negatives_and_extend_without_rewriting() {
    use super::export::{DatasetKind, export_yolo};
    use super::spec::{ObjectLibrary, SceneSpec};
    let root = repo();
    let lib = ObjectLibrary::load(&root.join("scenes/objects.yml")).unwrap();
    let cat = eyerac::catalog::Catalog::load(&root.join("config/tasks.yml")).unwrap();
    let templates = vec![SceneSpec::load(&root.join("scenes/kitchen-a.yml")).unwrap()];
    let out = std::env::temp_dir().join(format!("eyerac-yolo-roi-{}", std::process::id()));
    let icons = root.join("assets/icons");
    let (first, boxes) = export_yolo(&out, &export_plan(DatasetKind::Pictograms, "train", 0, 4, Some(256)), &templates, &lib, &cat, &icons).unwrap();
    let listing = |out: &std::path::Path| {
        let mut v: Vec<_> = std::fs::read_dir(out.join("images/train")).unwrap().map(|e| e.unwrap().file_name()).collect();
        v.sort();
        v
    };
    let before = listing(&out);
    let (second, more) = export_yolo(&out, &export_plan(DatasetKind::Pictograms, "train", 4, 2, Some(256)), &templates, &lib, &cat, &icons).unwrap();
    let after = listing(&out);
    assert_eq!(after.len(), first + second, "the second call added files, none overwritten");
    assert!(before.iter().all(|f| after.contains(f)));
    let (files, lines) = yolo_lines(&out, cat.tasks.len());
    assert_eq!((files, lines), (first + second, boxes + more));
    assert!(first > 4, "{first} crops from 4 frames: two per frame's pictograms and negatives");
    let empty = std::fs::read_dir(out.join("labels/train")).unwrap().filter(|e| std::fs::read_to_string(e.as_ref().unwrap().path()).unwrap().is_empty()).count();
    assert!(empty >= 1, "at least one negative crop");
    for f in &after {
        let m = opencv::imgcodecs::imread(out.join("images/train").join(f).to_str().unwrap(), opencv::imgcodecs::IMREAD_COLOR).unwrap();
        assert_eq!((opencv::prelude::MatTraitConst::cols(&m), opencv::prelude::MatTraitConst::rows(&m)), (256, 256), "{f:?}");
    }
    std::fs::remove_dir_all(&out).unwrap();
}

#[test]
fn crop_labels_keep_boxes_mostly_inside_clipped_and_drop_the_rest() {
    use super::export::crop_labels;
    let l = |b| (3u32, String::new(), b);
    let roi = [100, 100, 256, 256];
    // Inside: shifted into crop pixels.
    assert_eq!(crop_labels(&[l([150, 160, 40, 40])], roi), [(3, [50, 60, 40, 40])]);
    // 60 % inside: clipped and kept; 25 % inside: unlabelled; outside: gone.
    assert_eq!(crop_labels(&[l([76, 200, 60, 20])], roi), [(3, [0, 100, 36, 20])]);
    assert!(crop_labels(&[l([85, 200, 20, 20])], roi).is_empty());
    assert!(crop_labels(&[l([0, 0, 50, 50])], roi).is_empty());
}

#[test]
fn a_rendered_session_folder_has_frames_truth_and_camera_model() {
    let s = su("su3-2");
    let out = std::env::temp_dir().join(format!("eyerac-session-{}", std::process::id()));
    let (w, r) = super::export::render_session(&s, &out, 0.2, 10.0, 10.0, 120.0).unwrap();
    assert_eq!((w, r), (2, 2));
    for f in ["world/000001.png", "robot/color/000001.png", "robot/depth/000001.png", "camera_info.json"] {
        assert!(out.join(f).is_file(), "{f}");
    }
    let truth: Vec<super::truth::FrameTruth> = std::fs::read_to_string(out.join("robot.jsonl")).unwrap().lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    assert!(truth[0].pictograms.is_empty(), "SU3.2: no cards in the robot's view");
    assert_eq!(std::fs::read_to_string(out.join("gaze.jsonl")).unwrap().lines().count(), 24);
    let depth = opencv::imgcodecs::imread(out.join("robot/depth/000000.png").to_str().unwrap(), opencv::imgcodecs::IMREAD_UNCHANGED).unwrap();
    assert_eq!(opencv::prelude::MatTraitConst::typ(&depth), opencv::core::CV_16U);
    std::fs::remove_dir_all(&out).unwrap();
}

fn object(id: &str, class: &str, class_id: u32, bbox: Option<[u32; 4]>, visible_fraction: f64) -> super::truth::ObjectTruth {
    super::truth::ObjectTruth { id: id.into(), class: class.into(), class_id, position: [0.0; 3], depth_m: 0.8, bbox, visible_px: bbox.map_or(0, |b| b[2] * b[3]), visible_fraction }
}

fn robot_truth(objects: Vec<super::truth::ObjectTruth>) -> super::truth::FrameTruth {
    super::truth::FrameTruth { camera: "robot".into(), frame_index: 0, t: 0.0, width: 640, height: 480, objects, pictograms: vec![], gaze: None }
}

fn frame(index: u64) -> eyerac::schema::FrameRef {
    eyerac::schema::FrameRef { camera_id: "robot".into(), frame_index: index, timestamp: 12.5, host_timestamp: 1.7e9 }
}

#[test]
fn simulated_detector_reports_what_the_training_labels_hold_and_nothing_else() {
    use super::detector::SimulatedDetector;
    use super::export::DatasetKind;
    let t = robot_truth(vec![
        object("cup-1", "cup", 1, Some([100, 120, 60, 80]), 0.9),
        object("bottle-1", "bottle", 0, Some([300, 100, 40, 150]), 0.1), // mostly hidden: a detector would not be taught it
        object("plate-1", "plate", 4, None, 0.0),                        // not in view
        object("fork-1", "fork", 2, Some([500, 400, 3, 30]), 1.0),       // thinner than a labelled box
        object("book-1", "book", 6, Some([600, 440, 40, 40]), 0.6),      // cut by the image corner
    ]);
    let d = SimulatedDetector::new(DatasetKind::Objects).detect(&t, frame(7));
    let labels: Vec<&str> = d.boxes.iter().map(|b| b.label.as_str()).collect();
    assert_eq!(labels, ["cup", "book"]);
    assert_eq!(d.class_ids, [1, 6]);
    assert_eq!((d.boxes[0].x, d.boxes[0].y, d.boxes[0].width, d.boxes[0].height), (100.0, 120.0, 60.0, 80.0));
    assert_eq!((d.boxes[1].x + d.boxes[1].width, d.boxes[1].y + d.boxes[1].height), (640.0, 480.0));
    assert_eq!(d.frame, frame(7), "tagged with the image's own frame, so consumers pair them");
    assert_eq!((d.image_width, d.image_height), (640, 480));
    assert!(d.model.starts_with("scene-truth objects"), "{}", d.model);
    assert!(SimulatedDetector::new(DatasetKind::Objects).detect(&robot_truth(vec![]), frame(1)).boxes.is_empty());
}

#[test]
fn simulated_detector_misses_and_jitter_are_seeded_bounded_and_as_configured() {
    use super::detector::SimulatedDetector;
    use super::export::DatasetKind;
    let t = robot_truth(vec![object("cup-1", "cup", 1, Some([0, 200, 60, 80]), 1.0), object("box-1", "box", 5, Some([400, 300, 100, 90]), 1.0)]);
    let noisy = SimulatedDetector { miss_rate: 0.3, jitter_px: 4.0, seed: 9, ..SimulatedDetector::new(DatasetKind::Objects) }.validate().unwrap();
    let runs: Vec<_> = (0..2000).map(|i| noisy.detect(&t, frame(i))).collect();
    assert_eq!(runs[5], noisy.detect(&t, frame(5)), "same frame, same detections");
    let kept = runs.iter().map(|d| d.boxes.len()).sum::<usize>() as f64 / 4000.0;
    assert!((kept - 0.7).abs() < 0.03, "kept share {kept}");
    let mut dx = Vec::new();
    for d in &runs {
        for b in &d.boxes {
            assert!(b.x >= 0.0 && b.y >= 0.0 && b.x + b.width <= 640.0 && b.y + b.height <= 480.0, "{b:?}");
            if b.label == "box" {
                dx.push((b.x - 400.0) as f64);
            }
        }
    }
    let sd = (dx.iter().map(|v| v * v).sum::<f64>() / dx.len() as f64).sqrt();
    assert!((sd - 4.0).abs() < 0.4, "edge jitter σ {sd}");
    assert_ne!(runs[1].boxes, runs[2].boxes, "jitter differs frame to frame");
    for bad in [SimulatedDetector { miss_rate: 1.0, ..noisy }, SimulatedDetector { miss_rate: -0.1, ..noisy }, SimulatedDetector { jitter_px: f64::NAN, ..noisy }] {
        assert!(bad.validate().is_err(), "{bad:?}");
    }
}

#[test]
fn simulated_pictogram_detections_name_the_tasks_of_the_cards_in_view() {
    use super::detector::SimulatedDetector;
    use super::export::DatasetKind;
    let catalog = eyerac::catalog::Catalog::load(&repo().join("config/tasks.yml")).unwrap();
    let mut seen = 0;
    let mut tasks = std::collections::BTreeSet::new();
    // SU1, and the scenario of the task added after the paper's set.
    let (su1, hand_over) = (su("su1"), su("hand-over"));
    for (i, s) in (0..6).map(|i| (i, &su1)).chain((0..2).map(|i| (i, &hand_over))) {
        let t = 1.0 + i as f64 * 1.7;
        let (_, truth) = s.render_user(i, t).unwrap();
        let d = SimulatedDetector::new(DatasetKind::Pictograms).detect(&truth, eyerac::schema::FrameRef { camera_id: "world".into(), frame_index: i, timestamp: t, host_timestamp: t });
        for (b, c) in d.boxes.iter().zip(&d.class_ids) {
            assert_eq!(catalog.pictogram_classes()[*c as usize], b.label, "class id is the task's catalog position");
            assert!(catalog.task(&b.label).is_some());
            tasks.insert(b.label.clone());
            seen += 1;
        }
    }
    assert!(seen > 0, "SU1's user sees pictograms");
    assert!(["drink", "place", "pick", "hand-over"].iter().all(|t| tasks.contains(*t)), "{tasks:?}");
    assert_eq!(catalog.pictogram_classes().iter().position(|c| c == "hand-over"), Some(9), "appended: the paper's class ids stay");
}

#[test]
fn a_random_case_is_written_as_files_that_load_as_a_scenario_and_the_same_seed_gives_the_same_case() {
    use super::random_case::random_case;
    use super::spec::{ObjectLibrary, SceneSpec};
    let root = repo();
    let lib = ObjectLibrary::load(&root.join("scenes/objects.yml")).unwrap();
    let cat = eyerac::catalog::Catalog::load(&root.join("config/tasks.yml")).unwrap();
    let templates = vec![SceneSpec::load(&root.join("scenes/kitchen-a.yml")).unwrap(), SceneSpec::load(&root.join("scenes/kitchen-b.yml")).unwrap()];
    let photos = vec!["opencv:fruits.jpg".to_string(), "skimage:brick.png".to_string()];
    let base = std::env::temp_dir().join(format!("eyerac-random-case-{}", std::process::id()));
    let mut texts = Vec::new();
    for (k, other) in [(0, false), (1, false), (2, true)] {
        let mut c = random_case(3_000_007, &templates, &lib, &cat, &photos, other, 20);
        let dir = base.join(k.to_string());
        let path = c.write(&dir, &root.join("config/tasks.yml"), &root.join("scenes/objects.yml")).unwrap();
        let s = super::scenario::Scenario::load(&path, &root).unwrap();
        assert!((3..=8).contains(&c.user_scene.objects.len()), "{} objects", c.user_scene.objects.len());
        assert!(s.spec.gaze.looks.iter().any(|l| l.target.starts_with("pictogram:")));
        assert_eq!(s.spec.user.scene == s.spec.robot.scene, !other, "the other-table case names another scene");
        // Cards name tasks the robot does, never the stop pictogram, each on
        // an object its task takes, with no second look to script.
        for l in s.spec.gaze.looks.iter().filter_map(|l| l.target.strip_prefix("pictogram:")) {
            let o = c.user_scene.objects.iter().find(|o| o.id == l).unwrap();
            let task = cat.task(&o.pictogram.as_ref().unwrap().task).unwrap();
            assert_eq!(task.action, eyerac::catalog::Action::Task);
            assert!(task.objects.contains(&lib.types[&o.kind].class) && task.secondary.is_none(), "{} on a {}", task.name, o.kind);
        }
        texts.push(std::fs::read_to_string(&path).unwrap() + &std::fs::read_to_string(dir.join("user.yml")).unwrap());
    }
    assert_eq!(texts[0], texts[1], "a seed always gives the same case");
    std::fs::remove_dir_all(&base).unwrap();
    // Over many tables: every card on an object its task takes, and one card at least.
    for seed in 3_000_000..3_000_040 {
        let c = random_case(seed, &templates, &lib, &cat, &photos, false, 20);
        assert!(c.user_scene.objects.iter().any(|o| o.pictogram.is_some()), "seed {seed}: no card");
        for o in c.user_scene.objects.iter().filter(|o| o.pictogram.is_some()) {
            let task = cat.task(&o.pictogram.as_ref().unwrap().task).unwrap();
            assert!(task.objects.contains(&lib.types[&o.kind].class) && task.secondary.is_none(), "seed {seed}: {} on a {}", task.name, o.kind);
        }
    }
}

#[test]
fn a_natural_viewing_script_keeps_its_mix_and_its_intended_acts_at_known_times() {
    use super::natural_viewing::{ActStep, CARDED_LOOK_S, GLANCE_S, Table, natural_viewing};
    let table = Table { carded: vec![("cup".into(), [0.6, 0.1, 0.05]), ("bottle".into(), [0.7, -0.1, 0.08])], plain: vec!["plate".into()], centre: [0.65, 0.0], size: [0.8, 0.9] };
    let act = [ActStep::Card(2.0)];
    let s = natural_viewing(4_000_001, &table, 600.0, 34.0, &act).unwrap();
    assert_eq!(s, natural_viewing(4_000_001, &table, 600.0, 34.0, &act).unwrap(), "same seed, same script");
    assert_ne!(s.looks, natural_viewing(4_000_002, &table, 600.0, 34.0, &act).unwrap().looks);
    assert!(s.seconds >= 600.0 && s.seconds < 610.0, "{} s", s.seconds);
    // Every act has its 5 s within the script (the last one too).
    assert!(s.intended.iter().all(|i| i.start_s + super::natural_viewing::INTENDED_WITHIN_S <= s.seconds + 1e-9));
    // One intended act every ~34 s, each at the script time it names: a
    // look just above the card, then the act on it.
    assert!((14..=20).contains(&s.intended.len()), "{} intended acts", s.intended.len());
    let starts: Vec<f64> = s
        .looks
        .iter()
        .scan(0.0, |t, l| {
            let at = *t;
            *t += l.hold_s;
            Some(at)
        })
        .collect();
    let mut acts = std::collections::BTreeSet::new();
    for i in &s.intended {
        let k = starts.iter().position(|&t| (t - i.start_s).abs() < 1e-9).expect("an act starts a look");
        assert_eq!((s.looks[k].target.as_str(), s.looks[k].hold_s), (format!("pictogram:{}", i.object_id).as_str(), 2.0));
        assert!(s.looks[k - 1].target.starts_with("point:"), "{:?}", s.looks[k - 1]);
        acts.insert(k);
    }
    // The natural looks: 40 % on carded objects (± sampling), half of those
    // inside the card's box, each 0.3–2.5 s; glances at cards 0.25–0.75 s.
    let natural: Vec<&super::spec::Look> = s.looks.iter().enumerate().filter(|(k, _)| !acts.contains(k)).map(|(_, l)| l).collect();
    let on_card = natural.iter().filter(|l| l.target.starts_with("pictogram:") && l.hold_s >= CARDED_LOOK_S.0 && l.hold_s > GLANCE_S.1).count();
    let long_on_card = natural.iter().filter(|l| l.target.starts_with("pictogram:") && l.hold_s > 1.0).count();
    assert!(long_on_card >= 40, "{long_on_card} natural looks of over 1 s inside a card's box: the rule under test must meet them");
    assert!(natural.iter().filter(|l| l.target.starts_with("pictogram:")).all(|l| (GLANCE_S.0..CARDED_LOOK_S.1).contains(&l.hold_s)));
    assert!(on_card > 0 && natural.iter().any(|l| l.target.starts_with("object:")) && natural.iter().any(|l| l.target.starts_with("point:")));
    assert!(natural_viewing(1, &Table { carded: vec![], ..table.clone() }, 60.0, 34.0, &act).is_err());
}

#[test]
fn a_replayed_scene_repeats_head_gaze_and_truth_every_period_and_refuses_a_period_off_the_frames() {
    let mut s = su("su1");
    let period = s.spec.gaze.period_s();
    // 8.8 s at 10 fps is 88 frames; at 7 fps it is 61.6: no whole frame count.
    assert!(s.replay_every(1, 7.0).unwrap_err().to_string().contains("not a whole number of frames"));
    assert!(s.loop_s.is_none(), "a refused period changes nothing");
    let live = s.gaze(1.0 + period, 5).unwrap();
    assert_eq!(s.replay_every(1, 10.0).unwrap(), 88);
    for t in [1.0, 3.3, 6.1] {
        assert!(same_gaze(s.gaze(t + period, 5), s.gaze(t, 5)), "gaze at {t} s and a period later");
        let (a, b) = (s.head_pose(t + 2.0 * period), s.head_pose(t));
        assert!((a.translation.vector - b.translation.vector).norm() < 1e-9 && a.rotation.angle_to(&b.rotation) < 1e-9, "head at {t} s and two periods later");
    }
    // Without the loop the second pass differs (each visit its own accuracy
    // offset, the sway runs on): the replay is what makes them equal.
    assert!(!same_gaze(Some(live), s.gaze(1.0, 5)));
}

#[test]
fn prerendered_frames_are_the_replayed_scene_as_rendered_and_loop_with_its_truth() {
    use crate::capture::WorldFeed;
    let mut s = su("su1");
    s.render_scale = 0.1;
    // 8.8 s at 5 fps: 44 frames, each 128x72 before scaling up.
    let mut p = super::scenario::Prerendered::new(su_scaled("su1", 0.1), 1, 5.0).unwrap();
    assert_eq!(p.len(), 44);
    s.replay_every(1, 5.0).unwrap();
    for i in [0u64, 17, 43] {
        let t = i as f64 / 5.0;
        let (w, h, bgr, truth) = p.frame_with_truth(i, t).unwrap();
        let (bgr_later, truth_later) = {
            let (_, _, b, tr) = p.frame_with_truth(i + 44, t + 8.8).unwrap();
            (b, tr.unwrap())
        };
        let (rendered, rendered_truth) = s.render_user(i, t).unwrap();
        assert_eq!((w, h), (1280, 720));
        assert!(bgr == rendered && bgr_later == rendered, "frame {i}: as rendered, and again a period later");
        let truth = truth.unwrap();
        assert_eq!(truth.pictograms.iter().map(|p| p.bbox).collect::<Vec<_>>(), rendered_truth.pictograms.iter().map(|p| p.bbox).collect::<Vec<_>>());
        assert_eq!(truth_later.pictograms.iter().map(|p| p.bbox).collect::<Vec<_>>(), rendered_truth.pictograms.iter().map(|p| p.bbox).collect::<Vec<_>>());
        assert_eq!((truth_later.frame_index, truth_later.t), (i + 44, t + 8.8), "the truth names the frame served");
        let (served, meant) = (p.gaze(t + 8.8, 3).unwrap(), s.gaze(t, 3).unwrap());
        assert!((served.0[0] - meant.0[0]).abs() < 1e-9 && (served.0[1] - meant.0[1]).abs() < 1e-9 && served.1 == meant.1);
    }
    assert!(super::scenario::Prerendered::new(su_scaled("su1", 0.1), 1, 7.0).is_err());
}

/// Two gaze samples alike to within float rounding (the looped time is taken modulo the period).
fn same_gaze(a: Option<([f64; 2], f64, String)>, b: Option<([f64; 2], f64, String)>) -> bool {
    match (a, b) {
        (Some(a), Some(b)) => (a.0[0] - b.0[0]).abs() < 1e-9 && (a.0[1] - b.0[1]).abs() < 1e-9 && a.1 == b.1 && a.2 == b.2,
        (a, b) => a.is_none() && b.is_none(),
    }
}

fn su_scaled(name: &str, k: f64) -> Scenario {
    let mut s = su(name);
    s.render_scale = k;
    s
}
