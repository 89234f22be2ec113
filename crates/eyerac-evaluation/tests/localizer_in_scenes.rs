//! The localizer on the simulator's tables: SU scenes and random
//! tabletops rendered by eyerac-sim (RGB-D frames, camera poses, truth),
//! the accuracy bench in small (eyerac-evaluation). Integration tests:
//! production code never imports the simulator.

use std::path::PathBuf;

use eyerac::localizer::*;
use eyerac::schema::{BoundingBox, DepthImage};
use eyerac_evaluation::localizer as eval;
use eyerac_sim::scene::scenario::Scenario;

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
fn robot_view(s: &Scenario, index: u64) -> (RgbdGeometry, DepthImage, Iso, eyerac_sim::scene::truth::FrameTruth) {
    let (_, depth, info) = s.robot_messages(index, index as f64 / 15.0, 0.0).unwrap();
    let geom = RgbdGeometry::from_camera_info(&info).unwrap();
    let pose = iso_of_pose(info.base_from_camera.as_ref().unwrap()).unwrap();
    (geom, depth, pose, s.render_robot(index, 0.0).unwrap().truth)
}

#[test]
fn su1_objects_are_located_at_their_centres() {
    let s = su("su1");
    let (geom, depth, pose, truth) = robot_view(&s, 0);
    let mut errors = Vec::new();
    for o in truth.objects.iter().filter(|o| o.visible_fraction > 0.6) {
        let b = o.bbox.unwrap();
        let loc = match localize(&geom, &depth, &truth_box(b, &o.class), None, &pose, &LocalizerConfig::default()) {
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
fn cards_are_left_out_and_flat_objects_placed_from_their_box() {
    let s = su("su1");
    let (geom, depth, pose, truth) = robot_view(&s, 0);
    let cfg = LocalizerConfig::default();
    let mut checked = 0;
    for o in truth.objects.iter().filter(|o| o.visible_fraction > 0.6) {
        let Some(card) = truth.pictograms.iter().find(|p| p.object_id == o.id && p.bbox.is_some()) else { continue };
        let quad = card.corners_px.unwrap().map(|c| [c[0] as f32, c[1] as f32]);
        let b = truth_box(o.bbox.unwrap(), &o.class);
        let with = localize(&geom, &depth, &b, Some(&quad), &pose, &cfg).unwrap();
        let without = localize(&geom, &depth, &b, None, &pose, &cfg).unwrap();
        let err = |l: &Localization| (l.target.translation.vector - P3::from(o.position).coords).norm();
        eprintln!("{}: {:?} {:.1} mm with the card's quad ({} card points), {:?} {:.1} mm without", o.id, with.method, err(&with) * 1e3, with.card_points, without.method, err(&without) * 1e3);
        assert_eq!(without.card_points, 0);
        // Card points are counted as covered, never as holes.
        assert!(with.depth_coverage >= without.depth_coverage - 0.02, "{} vs {}", with.depth_coverage, without.depth_coverage);
        assert!(err(&with) < 0.012, "{}: {:.1} mm", o.id, err(&with) * 1e3);
        if o.class == "fork" {
            // 8 mm thick: its surface is within the table's depth noise.
            assert_eq!(with.method, CentreMethod::Flat);
            assert!(with.card_points > 50, "the card stands in the fork's box");
            // The same box reaching the image edge: not placed from the box.
            let b = o.bbox.unwrap();
            let cut = BoundingBox { x: 0.0, width: (b[0] + b[2]) as f32, ..truth_box(b, "fork") };
            if let Ok(l) = localize(&geom, &depth, &cut, Some(&quad), &pose, &cfg) {
                assert_ne!(l.method, CentreMethod::Flat, "a box at the image edge");
            }
        }
        checked += 1;
    }
    assert!(checked >= 2, "{checked} objects with a visible card");
    // A quad that is not finite is ignored, not trusted.
    let o = truth.objects.iter().find(|o| o.id == "cup-1").unwrap();
    let nan = [[f32::NAN; 2]; 4];
    let l = localize(&geom, &depth, &truth_box(o.bbox.unwrap(), "cup"), Some(&nan), &pose, &cfg).unwrap();
    assert_eq!(l.card_points, 0);
}

#[test]
fn localization_is_deterministic() {
    let s = su("su1");
    let (geom, depth, pose, truth) = robot_view(&s, 3);
    let o = truth.objects.iter().find(|o| o.id == "bottle-1").unwrap();
    let b = truth_box(o.bbox.unwrap(), "bottle");
    let a = localize(&geom, &depth, &b, None, &pose, &LocalizerConfig::default()).unwrap();
    let c = localize(&geom, &depth, &b, None, &pose, &LocalizerConfig::default()).unwrap();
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
    assert_eq!(localize(&geom, &empty, &b, None, &pose, &cfg).unwrap_err(), LocalizeError::NoDepth);
    // Holes: keep one depth pixel in ten.
    let mut sparse: Vec<u8> = depth.data.to_vec();
    for (i, px) in sparse.chunks_exact_mut(2).enumerate() {
        if i % 10 != 0 {
            px.copy_from_slice(&[0, 0]);
        }
    }
    let holes = DepthImage { data: arrow_buffer::Buffer::from_vec(sparse), ..depth.clone() };
    assert!(matches!(localize(&geom, &holes, &b, None, &pose, &cfg).unwrap_err(), LocalizeError::DepthHoles(c) if c < 0.2));
    // Boxes that are not boxes, or not in the image.
    for bad in [BoundingBox { width: f32::NAN, ..b.clone() }, BoundingBox { width: 1.0, ..b.clone() }, BoundingBox { x: 5000.0, ..b.clone() }, BoundingBox { x: -500.0, width: 100.0, ..b.clone() }] {
        assert!(matches!(localize(&geom, &depth, &bad, None, &pose, &cfg).unwrap_err(), LocalizeError::BadBox(_)), "{bad:?}");
    }
    // A depth frame of another size than the camera model says.
    let small = DepthImage { width: 320, height: 240, data: arrow_buffer::Buffer::from_vec(vec![0u8; 320 * 240 * 2]), ..depth.clone() };
    assert!(matches!(localize(&geom, &small, &b, None, &pose, &cfg).unwrap_err(), LocalizeError::SizeMismatch(_)));
}

#[test]
fn a_box_outside_the_depth_view_fails() {
    let s = su("su1");
    let (mut geom, depth, pose, truth) = robot_view(&s, 0);
    let cup = truth.objects.iter().find(|o| o.id == "cup-1").unwrap();
    let b = truth_box(cup.bbox.unwrap(), "cup");
    // Turn the depth camera 60° away: the cup's part of the colour image
    // is no longer in its view (the data still is, so only the model says so).
    geom.color_from_depth *= Iso::rotation(V3::new(0.0, 60f64.to_radians(), 0.0));
    match localize(&geom, &depth, &b, None, &pose, &LocalizerConfig::default()) {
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
    let loc = localize(&geom, &depth, &big, None, &pose, &LocalizerConfig::default()).unwrap();
    assert!(loc.background > loc.points.len() / 2, "{} background of {}", loc.background, loc.candidates);
    let e = (loc.target.translation.vector - V3::from(cup.position)).norm();
    assert!(e < 0.02, "{e}");
    assert!(loc.support.is_some_and(|p| p.normal.z > 0.99), "table found: {:?}", loc.support);
}

/// The repository's object library and task catalog.
fn library() -> (eyerac_sim::scene::spec::ObjectLibrary, eyerac::catalog::Catalog) {
    let r = repo();
    (eyerac_sim::scene::spec::ObjectLibrary::load(&r.join("scenes/objects.yml")).unwrap(), eyerac::catalog::Catalog::load(&r.join("config/tasks.yml")).unwrap())
}

/// Kitchen A's room and table with only `objects` (type, position) on it.
fn tabletop(objects: &[(&str, [f64; 2])]) -> eyerac_sim::scene::world::World {
    use eyerac_sim::scene::spec::{Placement, SceneSpec};
    let r = repo();
    let mut scene = SceneSpec::load(&r.join("scenes/kitchen-a.yml")).unwrap();
    scene.objects = objects.iter().enumerate().map(|(i, (kind, at))| Placement { id: format!("o{i}"), kind: kind.to_string(), at: *at, yaw_deg: 0.0, pictogram: None }).collect();
    let (lib, cat) = library();
    eyerac_sim::scene::world::World::build(&scene, &lib, &cat, &r.join("assets/icons"), &Default::default()).unwrap()
}

/// The first object of `world` seen from `eye` (looking at `at`) by the
/// 640×480 D455, localized from its true box.
fn locate_first(world: &eyerac_sim::scene::world::World, eye: [f64; 3], at: [f64; 3], cfg: &LocalizerConfig) -> (Result<Localization, LocalizeError>, P3) {
    let model = eyerac_sim::scene::rig::d455("d455-640x480").unwrap();
    let v = eval::robot_view(world, &model, P3::from(eye), P3::from(at), 0.0, 0, 1).unwrap();
    let o = v.truth.objects.iter().find(|o| o.id == "o0").unwrap();
    let b = truth_box(o.bbox.expect("in view"), &o.class);
    (localize(&v.geom, &v.depth, &b, None, &v.base_from_camera, cfg), P3::from(o.position))
}

#[test]
fn the_support_is_the_table_where_a_wall_holds_more_of_the_ring() {
    // Behind an object at a table's far edge (x = 1.07 m) the ring around
    // its box shows a strip of table and, beyond the edge, much more of the
    // wall below the table top (x = 1.45 m). The camera frame is the base
    // frame moved to the camera (0.3 m before the table, 0.4 m up).
    let camera = V3::new(0.3, 0.0, 0.4);
    let wobble = |i: usize| ((i as f64 * 12.9898).sin() * 43758.5453).fract() * 0.0014 - 0.0007;
    let mut ring = Vec::new();
    for i in 0..28 {
        for j in 0..30 {
            ring.push(V3::new(0.80 + i as f64 * 0.01, -0.15 + j as f64 * 0.01, wobble(ring.len())));
        }
    }
    let table = ring.len();
    for i in 0..50 {
        for j in 0..40 {
            ring.push(V3::new(1.45 + wobble(ring.len()), -0.20 + j as f64 * 0.01, -0.25 + i as f64 * 0.005));
        }
    }
    assert!(ring.len() - table > 2 * table, "the wall outnumbers the table");
    ring.iter_mut().for_each(|p| *p -= camera);
    let cfg = LocalizerConfig::default();
    let min_up = cfg.max_support_tilt_deg.to_radians().cos();
    let need = (cfg.min_support_share * ring.len() as f64).ceil() as usize;
    let (support, rms) = fit_plane(&ring, need, Some((V3::z(), min_up)), &cfg).expect("a support");
    // Under the middle of the table's strip, in the base frame.
    let table_top = Plane { normal: support.normal, d: support.d - support.normal.dot(&camera) }.distance(&V3::new(0.93, 0.0, 0.0));
    assert!(support.normal.z > 0.9999 && table_top.abs() < 0.001 && rms < 0.002, "{support:?} rms {rms}");
    // Unconstrained, the dominant plane is the wall: why the support is sought first.
    let (dominant, _) = fit_plane(&ring, need, None, &cfg).unwrap();
    assert!(dominant.normal.x.abs() > 0.99, "{dominant:?}");
}

#[test]
fn a_top_too_near_for_the_depth_camera_fails_instead_of_a_short_object() {
    // A 28 cm lamp seen from just above and beside it: its top is nearer
    // than the D455's 0.4 m, a hole in the depth, and its height would
    // come out short.
    let world = tabletop(&[("lamp", [0.6, 0.0])]);
    let at = [0.6, 0.0, 0.1];
    let near = [0.25, 0.0, 0.45];
    match locate_first(&world, near, at, &LocalizerConfig::default()).0 {
        Err(LocalizeError::TopNotMeasured(gap)) => assert!(gap > 0.3, "{gap}"),
        other => panic!("{other:?}"),
    }
    // Without the check the target is centimetres low.
    let (r, truth) = locate_first(&world, near, at, &LocalizerConfig { max_top_gap: 1.0, ..LocalizerConfig::default() });
    let e = r.unwrap().target.translation.vector - truth.coords;
    assert!(e.z < -0.03, "{e:?}");
    // Aimed low, the lamp's top is above the image (its box starts at row
    // 0): not measured either; unchecked, the target is centimetres off.
    let (low_eye, low_at) = ([0.05, 0.0, 0.3], [0.6, 0.0, -0.12]);
    for box_margin in [0.0, 0.1] {
        match locate_first(&world, low_eye, low_at, &LocalizerConfig { box_margin, ..LocalizerConfig::default() }).0 {
            Err(LocalizeError::TopNotMeasured(gap)) => assert_eq!(gap, 1.0, "margin {box_margin}"),
            other => panic!("margin {box_margin}: {other:?}"),
        }
    }
    let (r, truth) = locate_first(&world, low_eye, low_at, &LocalizerConfig { max_top_gap: 1.0, ..LocalizerConfig::default() });
    let e = r.unwrap().target.translation.vector - truth.coords;
    assert!(e.norm() > 0.02, "{e:?}");
    // 15 cm farther back the same lamp is measured whole.
    let (r, truth) = locate_first(&world, [0.1, 0.0, 0.45], at, &LocalizerConfig::default());
    assert!((r.unwrap().target.translation.vector - truth.coords).norm() < 0.01);
}

#[test]
fn a_lamp_seen_just_above_its_top_is_refused_by_its_round_top_not_sent_centimetres_short() {
    // At its top's height the camera sees the lamp's near rim only: the top
    // face's middle lies 3–4 cm in front of the centre.
    let world = tabletop(&[("lamp", [0.6, 0.0])]);
    let cat = library().1;
    for eye in [[0.15, 0.0, 0.31], [0.1, 0.0, 0.30]] {
        let (r, truth) = locate_first(&world, eye, [0.6, 0.0, 0.2], &LocalizerConfig::default());
        let l = r.unwrap();
        assert_eq!(l.method, CentreMethod::TopFace);
        assert!((l.target.translation.vector - truth.coords).norm() > 0.03, "{eye:?}: the rim's middle");
        assert!(cat.implausible("lamp", &l.measured()).is_some_and(|e| e.contains("not seen whole")), "{eye:?}: {:?}", l.top_aspect);
    }
    // From above, the same lamp's top is seen whole and passes.
    let (r, truth) = locate_first(&world, [0.1, 0.0, 0.45], [0.6, 0.0, 0.1], &LocalizerConfig::default());
    let l = r.unwrap();
    assert!((l.target.translation.vector - truth.coords).norm() < 0.01);
    assert_eq!(cat.implausible("lamp", &l.measured()), None, "{:?}", l.top_aspect);
}

#[test]
fn an_object_with_no_table_seen_around_it_gets_no_target() {
    // The camera at the table top's height sees the table edge-on: no
    // support around the box, only the lamp's front and the wall. The
    // visible surface's centroid lies centimetres in front of the centre.
    let world = tabletop(&[("lamp", [0.6, 0.0])]);
    for eye in [[0.1, 0.0, 0.03], [0.1, 0.0, 0.0]] {
        assert_eq!(locate_first(&world, eye, [0.6, 0.0, 0.1], &LocalizerConfig::default()).0.unwrap_err(), LocalizeError::NoSupport, "{eye:?}");
    }
}

/// `eyerac-localize bench` in small: random tabletops, `views` views.
fn bench_cases(views: usize, seed: u64, hide_card_quads: bool) -> Vec<eval::Case> {
    use eyerac_sim::scene::spec::SceneSpec;
    let r = repo();
    let temps = [SceneSpec::load(&r.join("scenes/kitchen-a.yml")).unwrap(), SceneSpec::load(&r.join("scenes/kitchen-b.yml")).unwrap()];
    let (lib, cat) = library();
    let opts = eval::EvalOptions { views, seed, box_jitter: 0.03, without_cards: false, hide_card_quads, min_visible: eval::MIN_VISIBLE };
    eval::evaluate(&temps, &lib, &cat, &r.join("assets/icons"), &opts, &LocalizerConfig::default()).unwrap()
}

#[test]
fn a_tall_thing_in_front_of_a_plate_is_not_taken_for_the_plate() {
    // Seed 31 of `eyerac-localize bench --min-visible 0.2` (objects mostly
    // hidden are cases too): a plate 36 % visible behind a 20 cm object.
    // The plate's 2 cm go with the table; what is left in its box is the
    // other object's surface, whose top would be the plate's target,
    // 256 mm off. The catalog says how high a plate rises over the table.
    let r = repo();
    let temps = [eyerac_sim::scene::spec::SceneSpec::load(&r.join("scenes/kitchen-a.yml")).unwrap(), eyerac_sim::scene::spec::SceneSpec::load(&r.join("scenes/kitchen-b.yml")).unwrap()];
    let (lib, cat) = library();
    let opts = eval::EvalOptions { views: 60, seed: 31, box_jitter: 0.03, without_cards: false, hide_card_quads: false, min_visible: 0.2 };
    let flat = ["plate", "fork", "spoon"];
    let run = |cat: &eyerac::catalog::Catalog| eval::evaluate(&temps, &lib, cat, &r.join("assets/icons"), &opts, &LocalizerConfig::default()).unwrap();
    // The height bound alone: the round-top check refuses the plate's slice too.
    let mut cat = cat;
    cat.object_sizes.values_mut().for_each(|s| s.round_top = false);
    let mut unchecked = cat.clone();
    unchecked.object_sizes.values_mut().for_each(|s| s.max_height_m = None);
    let far_off = |cases: &[eval::Case]| cases.iter().filter(|c| flat.contains(&c.class.as_str()) && c.result.as_ref().is_ok_and(|l| l.error_m > 0.1)).count();
    let (with, without) = (run(&cat), run(&unchecked));
    assert!(far_off(&without) >= 1, "the occluded plate is a case");
    assert_eq!(far_off(&with), 0);
    let refused: Vec<&String> = with.iter().filter(|c| c.class == "plate").filter_map(|c| c.result.as_ref().err()).collect();
    assert!(refused.iter().any(|e| e.contains("over the table")), "{refused:?}");
    // What lies flat and is seen is still located: only the occluded plate is lost.
    let located = |cases: &[eval::Case]| cases.iter().filter(|c| flat.contains(&c.class.as_str()) && c.result.as_ref().is_ok_and(|l| l.error_m <= 0.02)).count();
    assert_eq!(located(&with), located(&without));
}

#[test]
fn knowing_the_card_locates_flat_objects_behind_it() {
    // A card stands taller than a plate or a spoon: counted as the object,
    // it lifts and shifts the centre.
    let flat = |cases: &[eval::Case]| {
        let c: Vec<&eval::Case> = cases.iter().filter(|c| ["plate", "spoon", "fork"].contains(&c.class.as_str())).collect();
        (c.len(), eval::error_stats(&c).unwrap().0)
    };
    let (n, with) = flat(&bench_cases(16, 3, false));
    let (_, without) = flat(&bench_cases(16, 3, true));
    eprintln!("{n} flat objects: median {:.1} mm with the card's quad, {:.1} mm without", with * 1e3, without * 1e3);
    assert!(n >= 10, "{n} flat objects");
    assert!(with <= 0.01 && with < 0.8 * without, "{with} vs {without}");
}

#[test]
fn simulated_tabletops_meet_the_accuracy_goal() {
    // `eyerac-localize bench` with 40 views (the full run: 60, several
    // seeds). Seed 11 was the worst before the support was sought among
    // near-horizontal planes and unmeasured tops refused: p95 25 mm. Round
    // tops not seen whole are refused since (p95 13 → 11 mm; of the 7 so
    // refused 4 were 22–31 mm off, 3 bottles 10–14 mm): located ≥ 90 %.
    let cases = bench_cases(40, 11, false);
    let all: Vec<&eval::Case> = cases.iter().collect();
    let (p50, p95) = eval::error_stats(&all).unwrap();
    let located = cases.iter().filter(|c| c.result.is_ok()).count();
    eprintln!("{located} of {} located: p50 {:.1} mm, p95 {:.1} mm", cases.len(), p50 * 1e3, p95 * 1e3);
    assert!(cases.len() >= 100 && located * 100 >= cases.len() * 90, "{located} of {}", cases.len());
    assert!(p50 <= 0.01 && p95 <= 0.02, "p50 {p50}, p95 {p95}");
}

mod service_tests {
    use super::*;
    use eyerac::localizer::service::{LocalizerService, Output, ServiceConfig, parse_pose6};
    use eyerac::schema::{ArmState, GoalState, GoalStatus, MatchMethod, MatchResult, ObjectRole};

    struct Rig {
        s: Scenario,
        svc: LocalizerService,
    }

    fn rig(cfg: ServiceConfig) -> Rig {
        let s = su("su1");
        let cat = eyerac::catalog::Catalog::load(&repo().join("config/tasks.yml")).unwrap();
        Rig { s, svc: LocalizerService::new(cfg, cat) }
    }

    impl Rig {
        /// Feeds robot frame `index` (device time index/10 s, host 1000 + that).
        fn frame(&mut self, index: u64) {
            let t = index as f64 / 10.0;
            let (_, depth, info) = self.s.robot_messages(index, t, 1000.0 + t).unwrap();
            self.svc.on_camera_info(info);
            self.svc.on_depth(depth);
        }
        fn result(&self, selection_id: u64, task: &str, object: &str, role: ObjectRole, index: u64) -> MatchResult {
            let truth = self.s.render_robot(index, 0.0).unwrap().truth;
            let o = truth.objects.iter().find(|o| o.id == object).unwrap();
            let t = index as f64 / 10.0;
            MatchResult {
                selection_id,
                task: task.into(),
                role,
                method: Some(MatchMethod::Comparative),
                object: Ok((truth_box(o.bbox.unwrap(), &o.class), o.class_id)),
                robot_frame: eyerac::schema::FrameRef { camera_id: "robot".into(), frame_index: index, timestamp: t, host_timestamp: 1000.0 + t },
                deadline_host: 2015.0,
                ..Default::default()
            }
        }
        fn truth(&self, object: &str) -> V3 {
            V3::from(self.s.render_robot(0, 0.0).unwrap().truth.objects.iter().find(|o| o.id == object).unwrap().position)
        }
    }

    fn goal_of(out: &[Output]) -> &eyerac::schema::TaskGoal {
        match out {
            [Output::Goal(g)] => g,
            other => panic!("expected one goal, got {other:?}"),
        }
    }

    fn aborted(out: &[Output]) -> &GoalStatus {
        match out {
            [Output::Status(s)] if s.status == GoalState::Aborted => s,
            other => panic!("expected an abort, got {other:?}"),
        }
    }

    #[test]
    fn a_match_becomes_a_goal_at_the_object_from_the_same_robot_frame() {
        let mut r = rig(ServiceConfig::default());
        for i in 0..5 {
            r.frame(i);
        }
        let m = r.result(7, "drink", "cup-1", ObjectRole::Primary, 2);
        let out = r.svc.on_match_result(&m, 2000.0);
        let g = goal_of(&out);
        assert_eq!((g.goal_id.as_str(), g.selection_id, g.task.as_str(), g.frame_id.as_str()), ("selection-7", 7, "drink", "base"));
        let p = V3::new(g.target.position.x, g.target.position.y, g.target.position.z);
        assert!((p - r.truth("cup-1")).norm() < 0.015, "{p:?}");
        let cloud = g.points.to_points().unwrap();
        assert!(cloud.len() > 500 && g.extent.z > 0.06 && g.extent.z < 0.11, "{} points, extent {:?}", cloud.len(), g.extent);
        assert_eq!(g.timestamp, 1000.2);
        assert_eq!(g.deadline_host, 2015.0, "the selection's deadline goes on to the arm");
        // The same selection again is a duplicate, not a second goal.
        assert!(r.svc.on_match_result(&m, 2000.1).is_empty());
        assert_eq!(r.svc.drops.get("duplicate-result"), Some(&1));
    }

    #[test]
    fn an_object_whose_measured_size_does_not_fit_its_class_is_no_goal() {
        // The shipped catalog's cup range holds SU1's cup (the first test);
        // one that says cups are 0.2–0.3 m across does not.
        let mut cat = eyerac::catalog::Catalog::load(&repo().join("config/tasks.yml")).unwrap();
        cat.object_sizes.insert("cup".into(), eyerac::catalog::SizeRange { min_m: 0.2, max_m: 0.3, max_height_m: None, round_top: false });
        let mut r = Rig { s: su("su1"), svc: LocalizerService::new(ServiceConfig::default(), cat) };
        for i in 0..5 {
            r.frame(i);
        }
        let m = r.result(12, "drink", "cup-1", ObjectRole::Primary, 2);
        let s = aborted(&r.svc.on_match_result(&m, 2000.0)).clone();
        assert!(s.message.contains("a cup") && s.message.contains("mm across"), "{}", s.message);
        assert_eq!(r.svc.drops.get("implausible-size"), Some(&1));
    }

    #[test]
    fn a_target_outside_the_workspace_is_no_goal_but_a_counted_refusal() {
        // SU1's cup stands at x ≈ 0.56 m: a workspace ending at 0.4 m leaves it out.
        let ws = eyerac::workspace::Workspace::parse("0.05,0.4,-0.8,0.8,-0.05,0.6").unwrap();
        let mut r = rig(ServiceConfig { workspace: ws, ..ServiceConfig::default() });
        for i in 0..5 {
            r.frame(i);
        }
        let m = r.result(10, "drink", "cup-1", ObjectRole::Primary, 2);
        let s = aborted(&r.svc.on_match_result(&m, 2000.0)).clone();
        assert!(s.message.contains("out of reach") && s.message.contains("workspace"), "{}", s.message);
        assert_eq!(r.svc.drops.get("outside-workspace"), Some(&1));
        // The default workspace holds the rig's table: the same look is a goal.
        let mut r = rig(ServiceConfig::default());
        for i in 0..5 {
            r.frame(i);
        }
        goal_of(&r.svc.on_match_result(&r.result(10, "drink", "cup-1", ObjectRole::Primary, 2), 2000.0));
    }

    #[test]
    fn a_match_past_its_deadline_is_aborted_not_located() {
        let mut r = rig(ServiceConfig::default());
        for i in 0..5 {
            r.frame(i);
        }
        let m = r.result(8, "drink", "cup-1", ObjectRole::Primary, 2);
        assert!(aborted(&r.svc.on_match_result(&m, 2015.5)).message.contains("expired"));
        let no_deadline = MatchResult { selection_id: 9, deadline_host: f64::NAN, ..m };
        assert!(aborted(&r.svc.on_match_result(&no_deadline, 2000.0)).message.contains("expired"));
    }

    #[test]
    fn no_depth_for_the_frame_or_no_camera_pose_aborts_with_the_reason() {
        let mut r = rig(ServiceConfig::default());
        let m = r.result(1, "drink", "cup-1", ObjectRole::Primary, 9);
        assert!(aborted(&r.svc.on_match_result(&m, 1.0)).message.contains("no camera_info"));
        r.frame(0);
        let m = r.result(2, "drink", "cup-1", ObjectRole::Primary, 9);
        let s = aborted(&r.svc.on_match_result(&m, 1.0)).clone();
        assert_eq!(s.goal_id, "selection-2");
        assert!(s.message.contains("no depth frame for robot frame 9"), "{}", s.message);
        // A hand-eye setting without arm states: no pose, no goal.
        let mut r = rig(ServiceConfig { ee_from_camera: Some(Iso::identity()), ..Default::default() });
        r.frame(0);
        let m = r.result(3, "drink", "cup-1", ObjectRole::Primary, 0);
        assert!(aborted(&r.svc.on_match_result(&m, 1.0)).message.contains("no arm state"));
        // A task the catalog does not know.
        let m = r.result(4, "juggle", "cup-1", ObjectRole::Primary, 0);
        assert!(aborted(&r.svc.on_match_result(&m, 1.0)).message.contains("not in the catalog"));
    }

    #[test]
    fn the_camera_pose_can_come_from_the_arm_and_the_hand_eye_calibration() {
        let he = &su("su1").spec.robot.hand_eye.clone();
        let he_text = format!("{},{},{},{},{},{}", he.translation[0], he.translation[1], he.translation[2], he.rpy_deg[0], he.rpy_deg[1], he.rpy_deg[2]);
        let mut r = rig(ServiceConfig { ee_from_camera: Some(parse_pose6(&he_text).unwrap()), ..Default::default() });
        r.frame(0);
        let ee = pose_of_iso(&r.s.base_from_ee);
        r.svc.on_arm_state(ArmState { frame_id: "base".into(), ee_pose: ee, moving: false, goal_id: String::new(), timestamp: 1000.03 });
        let out = r.svc.on_match_result(&r.result(5, "pick", "bottle-1", ObjectRole::Primary, 0), 1.0);
        let g = goal_of(&out);
        let p = V3::new(g.target.position.x, g.target.position.y, g.target.position.z);
        assert!((p - r.truth("bottle-1")).norm() < 0.015);
        // An arm state too far from the frame's time does not count.
        let mut r2 = rig(ServiceConfig { ee_from_camera: Some(Iso::identity()), ..Default::default() });
        r2.frame(0);
        r2.svc.on_arm_state(ArmState { frame_id: "base".into(), ee_pose: ee, moving: false, goal_id: String::new(), timestamp: 1003.0 });
        assert!(aborted(&r2.svc.on_match_result(&r2.result(6, "pick", "bottle-1", ObjectRole::Primary, 0), 1.0)).message.contains("within 100 ms"));
        assert!(parse_pose6("1,2,3").is_err() && parse_pose6("1,2,3,4,5,nan").is_err());
    }

    #[test]
    fn fill_cup_waits_for_the_second_object_and_refuses_the_same_one_twice() {
        let mut r = rig(ServiceConfig::default());
        r.frame(0);
        assert!(r.svc.on_match_result(&r.result(8, "fill-cup", "bottle-1", ObjectRole::Primary, 0), 1.0).is_empty());
        let out = r.svc.on_match_result(&r.result(8, "fill-cup", "cup-1", ObjectRole::Secondary, 0), 1.2);
        let g = goal_of(&out);
        let s = g.secondary_target.expect("second target");
        assert!((V3::new(s.position.x, s.position.y, s.position.z) - r.truth("cup-1")).norm() < 0.015);
        assert!((V3::new(g.target.position.x, g.target.position.y, g.target.position.z) - r.truth("bottle-1")).norm() < 0.015);
        // The same object as both: refused.
        r.svc.on_match_result(&r.result(9, "fill-cup", "cup-1", ObjectRole::Primary, 0), 2.0);
        assert!(aborted(&r.svc.on_match_result(&r.result(9, "fill-cup", "cup-1", ObjectRole::Secondary, 0), 2.1)).message.contains("is the first one"));
        // No second result in time: aborted by the tick.
        r.svc.on_match_result(&r.result(10, "fill-cup", "bottle-1", ObjectRole::Primary, 0), 3.0);
        assert!(r.svc.tick(4.0).is_empty());
        assert!(aborted(&r.svc.tick(6.5)).message.contains("second object"));
        // A rejected second object: nothing is sent, the primary is dropped.
        r.svc.on_match_result(&r.result(11, "fill-cup", "bottle-1", ObjectRole::Primary, 0), 7.0);
        let mut rejected = r.result(11, "fill-cup", "cup-1", ObjectRole::Secondary, 0);
        rejected.object = Err("no match".into());
        assert!(r.svc.on_match_result(&rejected, 7.1).is_empty());
        assert!(r.svc.tick(20.0).is_empty());
    }

    #[test]
    fn robot_statuses_are_relayed_and_bad_inputs_counted() {
        let mut r = rig(ServiceConfig::default());
        let st = GoalStatus { goal_id: "selection-1".into(), status: GoalState::Executing, message: String::new(), timestamp: 1.0 };
        assert_eq!(r.svc.on_goal_status(st.clone()), vec![Output::Status(st)]);
        let (_, mut depth, mut info) = r.s.robot_messages(0, 0.0, 0.0).unwrap();
        depth.depth_scale = 0.0;
        r.svc.on_depth(depth);
        info.color.fx = f64::NAN;
        r.svc.on_camera_info(info);
        r.svc.on_arm_state(ArmState { frame_id: "world".into(), ..Default::default() });
        assert_eq!([r.svc.drops.get("bad-depth"), r.svc.drops.get("bad-camera-info"), r.svc.drops.get("arm-frame")], [Some(&1); 3]);
    }
}
