use std::path::PathBuf;

use super::*;
use crate::scene::scenario::Scenario;
use crate::schema::{BoundingBox, DepthImage};

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..").canonicalize().unwrap()
}

fn su(name: &str) -> Scenario {
    Scenario::load(&repo().join(format!("scenarios/{name}.yml")), &repo()).unwrap()
}

fn truth_box(b: [u32; 4], label: &str) -> BoundingBox {
    BoundingBox { x: b[0] as f32, y: b[1] as f32, width: b[2] as f32, height: b[3] as f32, confidence: 0.9, label: label.into() }
}

/// The robot view of a scenario: geometry, one depth frame, camera pose, truth.
fn robot_view(s: &Scenario, index: u64) -> (RgbdGeometry, DepthImage, Iso, crate::scene::truth::FrameTruth) {
    let (_, depth, info) = s.robot_messages(index, index as f64 / 15.0, 0.0).unwrap();
    let geom = RgbdGeometry::from_camera_info(&info).unwrap();
    let pose = iso_of_pose(info.base_to_camera.as_ref().unwrap()).unwrap();
    (geom, depth, pose, s.render_robot(index, 0.0).unwrap().truth)
}

#[test]
fn su1_objects_are_located_at_their_centres() {
    let s = su("su1");
    let (geom, depth, pose, truth) = robot_view(&s, 0);
    let mut errors = Vec::new();
    for o in truth.objects.iter().filter(|o| o.visible_fraction > 0.6) {
        let b = o.bbox.unwrap();
        let loc = match localize(&geom, &depth, &truth_box(b, &o.class), &pose, &LocalizerConfig::default()) {
            Ok(l) => l,
            Err(e) => panic!("{}: {e}", o.id),
        };
        let t = P3::from(o.position);
        let e = (loc.target.translation.vector - t.coords).norm();
        let ec = (loc.centroid - t).norm();
        let d = loc.target.translation.vector - t.coords;
        eprintln!("  d = [{:.1} {:.1} {:.1}] mm extent {:.0?} mm", d.x * 1e3, d.y * 1e3, d.z * 1e3, (loc.extent * 1e3).as_slice());
        eprintln!("{} {:?} {:.1} mm (centroid {:.1} mm) {} pts, depth {:.2} m", o.id, loc.method, e * 1e3, ec * 1e3, loc.points.len(), o.depth_m);
        errors.push(e);
    }
    assert!(errors.len() >= 4, "{} objects visible", errors.len());
    let med = percentile(&errors, 0.5);
    assert!(med < 0.01, "median error {med}");
    assert!(errors.iter().all(|e| *e < 0.025), "{errors:?}");
}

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
    assert!(Lens::new(&k("kannala_brandt4", vec![0.0; 4])).unwrap_err().contains("not supported"));
    assert!(Lens::new(&k("brown_conrady", vec![0.1; 3])).unwrap_err().contains("5 coefficients"));
    assert!(Lens::new(&Intrinsics { fx: 0.0, ..k("none", vec![]) }).is_err());
}

#[test]
fn localization_is_deterministic() {
    let s = su("su1");
    let (geom, depth, pose, truth) = robot_view(&s, 3);
    let o = truth.objects.iter().find(|o| o.id == "bottle-1").unwrap();
    let b = truth_box(o.bbox.unwrap(), "bottle");
    let a = localize(&geom, &depth, &b, &pose, &LocalizerConfig::default()).unwrap();
    let c = localize(&geom, &depth, &b, &pose, &LocalizerConfig::default()).unwrap();
    assert_eq!(a, c);
}

#[test]
fn holes_missing_depth_and_bad_boxes_fail_explicitly() {
    let s = su("su1");
    let (geom, depth, pose, truth) = robot_view(&s, 0);
    let cup = truth.objects.iter().find(|o| o.id == "cup-1").unwrap();
    let b = truth_box(cup.bbox.unwrap(), "cup");
    let cfg = LocalizerConfig::default();
    // No depth at all.
    let empty = DepthImage { data: arrow_buffer::Buffer::from_vec(vec![0u8; depth.data.len()]), ..depth.clone() };
    assert_eq!(localize(&geom, &empty, &b, &pose, &cfg).unwrap_err(), LocalizeError::NoDepth);
    // Holes: keep one depth pixel in ten.
    let mut sparse: Vec<u8> = depth.data.to_vec();
    for (i, px) in sparse.chunks_exact_mut(2).enumerate() {
        if i % 10 != 0 {
            px.copy_from_slice(&[0, 0]);
        }
    }
    let holes = DepthImage { data: arrow_buffer::Buffer::from_vec(sparse), ..depth.clone() };
    assert!(matches!(localize(&geom, &holes, &b, &pose, &cfg).unwrap_err(), LocalizeError::DepthHoles(c) if c < 0.2));
    // Boxes that are not boxes, or not in the image.
    for bad in [
        BoundingBox { width: f32::NAN, ..b.clone() },
        BoundingBox { width: 1.0, ..b.clone() },
        BoundingBox { x: 5000.0, ..b.clone() },
        BoundingBox { x: -500.0, width: 100.0, ..b.clone() },
    ] {
        assert!(matches!(localize(&geom, &depth, &bad, &pose, &cfg).unwrap_err(), LocalizeError::BadBox(_)), "{bad:?}");
    }
    // A depth frame of another size than the camera model says.
    let small = DepthImage { width: 320, height: 240, data: arrow_buffer::Buffer::from_vec(vec![0u8; 320 * 240 * 2]), ..depth.clone() };
    assert!(matches!(localize(&geom, &small, &b, &pose, &cfg).unwrap_err(), LocalizeError::SizeMismatch(_)));
}

#[test]
fn a_box_outside_the_depth_view_fails() {
    let s = su("su1");
    let (mut geom, depth, pose, truth) = robot_view(&s, 0);
    let cup = truth.objects.iter().find(|o| o.id == "cup-1").unwrap();
    let b = truth_box(cup.bbox.unwrap(), "cup");
    // Turn the depth camera 60° away: the cup's part of the colour image
    // is no longer in its view (the data still is, so only the model says so).
    geom.depth_to_color = geom.depth_to_color * Iso::rotation(V3::new(0.0, 60f64.to_radians(), 0.0));
    match localize(&geom, &depth, &b, &pose, &LocalizerConfig::default()) {
        Err(LocalizeError::OutsideDepthFov(share)) => assert!(share > 0.2),
        other => panic!("{other:?}"),
    }
}

#[test]
fn background_inside_the_box_is_removed() {
    // A box twice the cup's size holds table and wall: the target stays on the cup.
    let s = su("su1");
    let (geom, depth, pose, truth) = robot_view(&s, 0);
    let cup = truth.objects.iter().find(|o| o.id == "cup-1").unwrap();
    let [x, y, w, h] = cup.bbox.unwrap();
    let big = BoundingBox { x: x as f32 - w as f32 * 0.5, y: y as f32 - h as f32 * 0.5, width: w as f32 * 2.0, height: h as f32 * 2.0, confidence: 0.9, label: "cup".into() };
    let loc = localize(&geom, &depth, &big, &pose, &LocalizerConfig::default()).unwrap();
    assert!(loc.background > loc.points.len() / 2, "{} background of {}", loc.background, loc.candidates);
    let e = (loc.target.translation.vector - V3::from(cup.position)).norm();
    assert!(e < 0.02, "{e}");
    assert!(loc.support.is_some_and(|p| p.normal.z > 0.99), "table found: {:?}", loc.support);
}

#[test]
fn simulated_tabletops_meet_the_median_accuracy() {
    // A small version of `eyerac-localize bench` (the full run prints p95).
    use crate::scene::spec::{ObjectLibrary, SceneSpec};
    let r = repo();
    let temps = [SceneSpec::load(&r.join("scenes/kitchen-a.yml")).unwrap(), SceneSpec::load(&r.join("scenes/kitchen-b.yml")).unwrap()];
    let lib = ObjectLibrary::load(&r.join("scenes/objects.yml")).unwrap();
    let cat = crate::catalog::Catalog::load(&r.join("config/tasks.yml")).unwrap();
    let cases = eval::evaluate(&temps, &lib, &cat, &r.join("assets/icons"), &eval::EvalOptions { views: 8, seed: 3, box_jitter: 0.03 }, &LocalizerConfig::default()).unwrap();
    let all: Vec<&eval::Case> = cases.iter().collect();
    let (p50, _) = eval::error_stats(&all).unwrap();
    let located = cases.iter().filter(|c| c.result.is_ok()).count();
    assert!(cases.len() >= 20 && located * 10 >= cases.len() * 9, "{located} of {}", cases.len());
    assert!(p50 <= 0.01, "median {p50}");
}
