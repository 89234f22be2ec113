//! The matcher on the simulator's tables: SU scenes rendered by
//! eyerac-sim, the user's looks cut as the gaze cursor cuts them and the
//! robot's boxes from the scene's truth (eyerac-evaluation's oracle).
//! Integration tests: production code never imports the simulator.

use opencv::core::Mat;
use opencv::prelude::*;

use eyerac::matcher::features::{Features, detect};
use eyerac::matcher::*;
use eyerac::schema::{BoundingBox, Detections, Image, MatchMethod};
use eyerac_evaluation::matcher as eval;

fn bbox(label: &str, x: f32, y: f32, w: f32, h: f32) -> BoundingBox {
    BoundingBox { x, y, width: w, height: h, confidence: 0.9, label: label.into() }
}

/// The SU1 and SU3.1 robot frames with oracle boxes, and the user's looks
/// (cup, fork, bottle, …) cut as the gaze cursor cuts them.
fn su_case(path: &str, looks: usize) -> (eval::OracleRobot, Vec<eval::Look>) {
    use eyerac_sim::scene::scenario::{Scenario, repo_root_of};
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").join(path);
    let s = Scenario::load(&path, &repo_root_of(&path)).unwrap();
    let robot = eval::oracle_robot(&s, 3).unwrap();
    let scale = eyerac::gaze_cursor::CursorConfig::default().cutout_scale;
    let looks = eval::look_times(&s, looks).iter().enumerate().filter_map(|(i, &t)| eval::user_view(&s, i as u64, t).unwrap()?.look(scale)).collect();
    (robot, looks)
}

/// Decides a look on robot frame `frame`: Some(object id) or None.
fn decide(cfg: &MatcherConfig, look: &eval::Look, robot: &eval::OracleRobot, frame: usize) -> (Option<String>, Decision) {
    let c = cutout_of_image(cfg, &look.cutout, Some(&look.card)).unwrap();
    let d = find_object(cfg, &c, &look.allowed, &robot.frames[frame], &robot.detections, None).unwrap();
    (d.object.clone().ok().map(|i| robot.object_ids[i].clone()), d)
}

#[test]
fn a_cutout_described_smaller_keeps_its_keypoints_in_its_own_pixels() {
    let (_, looks) = su_case("scenarios/su1.yml", 1);
    let cutout = &looks[0].cutout;
    let whole = describe_cutout(&MatcherConfig::default(), cutout).unwrap();
    let small = describe_cutout(&MatcherConfig { cutout_short_px: 120.0, ..MatcherConfig::default() }, cutout).unwrap();
    assert!(small.len() >= 10 && small.len() < whole.len(), "{} of {}", small.len(), whole.len());
    let xs: Vec<f32> = (0..small.len()).map(|i| small.point(i).unwrap().0).collect();
    let (lo, hi) = xs.iter().fold((f32::MAX, f32::MIN), |(lo, hi), &x| (lo.min(x), hi.max(x)));
    // Spread over the cutout as it came, not over the 120 px copy.
    assert!(lo >= 0.0 && hi < cutout.width as f32 && hi > 0.6 * cutout.width as f32, "{lo}..{hi} in {}", cutout.width);
    // A cutout already that small is described as it comes.
    let same = describe_cutout(&MatcherConfig { cutout_short_px: 4000.0, ..MatcherConfig::default() }, cutout).unwrap();
    assert_eq!(same.len(), whole.len());
}

#[test]
fn a_cutout_sent_ahead_is_described_once_and_its_selection_decided_as_without() {
    use eyerac::matcher::service::MatcherService;
    use eyerac::schema::{FrameRef, Selection};
    let (robot, looks) = su_case("scenarios/su1.yml", 2);
    let now = 100.0;
    let frame = FrameRef { camera_id: "robot".into(), frame_index: 3, timestamp: now, host_timestamp: now };
    let colour = {
        let m = &robot.frames[0];
        Image { width: m.cols() as u32, height: m.rows() as u32, encoding: "bgr8".into(), data: arrow_buffer::Buffer::from_vec(m.data_bytes().unwrap().to_vec()), frame: frame.clone() }
    };
    let dets = Detections { frame: frame.clone(), ..robot.detections.clone() };
    let mut decided = Vec::new();
    for with_ahead in [false, true] {
        let mut svc = MatcherService::new(MatcherConfig::default());
        svc.on_robot_image(colour.clone(), now);
        svc.on_robot_detections(dets.clone(), now);
        let mut out = Vec::new();
        for (i, look) in looks.iter().enumerate() {
            if with_ahead {
                svc.on_cutout_ahead(look.cutout.clone()).unwrap();
                svc.on_cutout_ahead(look.cutout.clone()).unwrap(); // sent twice: described once
            }
            let card = &look.card;
            let sel = Selection {
                selection_id: i as u64 + 1,
                task: "drink".into(),
                allowed_classes: look.allowed.clone(),
                pictogram: BoundingBox { x: card.x + 10.0, y: card.y + 20.0, ..card.clone() },
                cutout: look.cutout.clone(),
                cutout_x: 10,
                cutout_y: 20,
                ..Selection::default()
            };
            out.extend(svc.on_selection(sel, now + 0.1));
        }
        let n = looks.len() as u64;
        assert_eq!(svc.ahead.counts(), if with_ahead { (n, 0) } else { (0, n) });
        decided.push(out);
    }
    assert_eq!(decided[0].len(), looks.len());
    assert!(decided[0].iter().any(|r| r.object.is_ok()), "{:?}", decided[0]);
    assert_eq!(decided[0], decided[1]);
    // A cutout that differs in one pixel is not taken for the one described.
    let mut svc = MatcherService::new(MatcherConfig::default());
    svc.on_cutout_ahead(looks[0].cutout.clone()).unwrap();
    let mut changed = looks[0].cutout.data.as_slice().to_vec();
    changed[0] ^= 1;
    let other = Image { data: arrow_buffer::Buffer::from_vec(changed), ..looks[0].cutout.clone() };
    assert!(svc.ahead.features_of(&other).is_none());
    assert!(svc.ahead.features_of(&looks[0].cutout).is_some());
    // A truncated cutout is refused with a reason, not described.
    let short = Image { data: arrow_buffer::Buffer::from_vec(vec![0u8; 10]), ..looks[0].cutout.clone() };
    assert!(svc.on_cutout_ahead(short).is_err());
}

#[test]
fn the_surround_check_stops_the_same_card_on_another_object() {
    let cfg = MatcherConfig::default();
    // The same inliers asked for, without the check.
    let unchecked = MatcherConfig { surround_max_distance: 0.0, min_inliers: cfg.surround_min_inliers, ..cfg.clone() };
    // Same scene: the check lets correct sends through, never a wrong one.
    let (robot, looks) = su_case("scenarios/su1.yml", 6);
    let (_, robot_truth) = robot_truth("scenarios/su1.yml");
    let (mut sent, mut placed) = (0, 0);
    for look in &looks {
        let (got, d) = decide(&cfg, look, &robot, 0);
        if let Some(id) = got {
            assert_eq!(id, look.object_id, "{d:?}");
            // The homography also says where the card is, for the localizer:
            // around the true card, about its size. (Not where it folds the
            // card and the surround was placed by a similarity instead.)
            let Some(q) = d.card else {
                sent += 1;
                continue;
            };
            placed += 1;
            let t = robot_truth.pictograms.iter().find(|p| p.object_id == id).unwrap().corners_px.unwrap();
            let area = |q: [[f64; 2]; 4]| (0..4).map(|i| q[i][0] * q[(i + 1) % 4][1] - q[(i + 1) % 4][0] * q[i][1]).sum::<f64>().abs() / 2.0;
            let qd = q.map(|p| [p[0] as f64, p[1] as f64]);
            let (cx, cy) = ((t[0][0] + t[2][0]) / 2.0, (t[0][1] + t[2][1]) / 2.0);
            let (qx, qy) = ((qd[0][0] + qd[2][0]) / 2.0, (qd[0][1] + qd[2][1]) / 2.0);
            assert!((cx - qx).hypot(cy - qy) < 0.25 * area(t).sqrt(), "card centre ({qx:.0}, {qy:.0}), true ({cx:.0}, {cy:.0})");
            assert!((0.5..2.5).contains(&(area(qd) / area(t))), "card area {:.0} px², true {:.0}", area(qd), area(t));
            sent += 1;
        } else {
            assert_eq!(d.card, None, "a rejection places no card");
        }
    }
    assert!(sent >= 1, "SU1: nothing sent in {} looks", looks.len());
    assert!(placed >= 1, "no accepted match placed its card");
    // Another table with the same cards: without the check the card alone
    // sends wrong objects; with it, nothing is sent, each with its reason.
    let (robot, looks) = su_case("scenarios/su3-1.yml", 6);
    let mut false_unchecked = 0;
    for look in &looks {
        false_unchecked += decide(&unchecked, look, &robot, 0).0.is_some() as usize;
        let (got, d) = decide(&cfg, look, &robot, 0);
        assert_eq!(got, None, "SU3.1 sent {got:?} for {}: {d:?}", look.object_id);
        assert!(d.object.unwrap_err().len() > 10);
    }
    assert!(false_unchecked >= 1, "the check must be what stops SU3.1 here");
}

#[test]
fn the_surround_check_refuses_what_it_cannot_check() {
    let (robot, looks) = su_case("scenarios/su1.yml", 1);
    let cfg = MatcherConfig::default();
    let look = &looks[0];
    let c = cutout_of_image(&cfg, &look.cutout, Some(&look.card)).unwrap();
    let identity = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    let colour = bgr(&look.cutout).unwrap().unwrap();
    // The cutout against itself: the same colours.
    let same = surround_distance(&cfg, &c, &colour, &identity).unwrap().unwrap();
    assert!(same < 0.05, "{same}");
    // A homography that squashes the card to a point: no surround to compare.
    let squash = [1e-3, 0.0, 10.0, 0.0, 1e-3, 10.0, 0.0, 0.0, 1.0];
    assert!(surround_distance(&cfg, &c, &colour, &squash).unwrap().unwrap_err().contains("too small"));
    // A mirroring homography is no placement of the card.
    let mirror = [-1.0, 0.0, colour.cols() as f64, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    assert!(surround_distance(&cfg, &c, &colour, &mirror).unwrap().unwrap_err().contains("mirrors"));
    // A gray robot image, or a cutout without colour: not checked, not sent.
    let gray_robot = {
        let mut g = Mat::default();
        opencv::imgproc::cvt_color_def(&robot.frames[0], &mut g, opencv::imgproc::COLOR_BGR2GRAY).unwrap();
        g
    };
    let d = find_object(&cfg, &c, &look.allowed, &gray_robot, &robot.detections, None).unwrap();
    assert!(d.object.is_err(), "{d:?}");
    let no_colour = cutout_features(&cfg, &gray(&look.cutout).unwrap(), Some(&look.card)).unwrap();
    let d = find_object(&cfg, &no_colour, &look.allowed, &robot.frames[0], &robot.detections, None).unwrap();
    assert!(d.object.is_err(), "{d:?}");
}

#[test]
fn a_folding_homography_gives_way_to_a_similarity_of_the_same_pairs() {
    let (_, looks) = su_case("scenarios/su1.yml", 1);
    let cfg = MatcherConfig::default();
    let look = &looks[0];
    let c = cutout_of_image(&cfg, &look.cutout, Some(&look.card)).unwrap();
    let colour = bgr(&look.cutout).unwrap().unwrap();
    let view = RobotView::of(&colour).unwrap();
    // The cutout against itself, matched point for point, but with a
    // homography that mirrors the card (as one fitted on a few clustered
    // inliers can): the surround is still measured, by the pairs' similarity.
    let mirror = [-1.0, 0.0, colour.cols() as f64, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    let pts: Vec<(f32, f32)> = (0..12).map(|i| (20.0 + 9.0 * i as f32, 15.0 + 7.0 * (i % 4) as f32)).collect();
    assert_eq!(surround_ok(&cfg, &c, &view, Some(&mirror), &pts, &pts).unwrap(), Ok(()));
    // Without pairs to fit, the homography's verdict stands: not checked, not sent.
    let why = surround_ok(&cfg, &c, &view, Some(&mirror), &[], &[]).unwrap().unwrap_err();
    assert!(why.contains("surround not checked") && why.contains("mirrors"), "{why}");
    // The similarity places, it does not excuse: the same placement on a
    // robot image of other colours is measured and refused.
    let blue = Mat::new_rows_cols_with_default(colour.rows(), colour.cols(), opencv::core::CV_8UC3, opencv::core::Scalar::new(255.0, 0.0, 0.0, 0.0)).unwrap();
    let other = surround_ok(&cfg, &c, &RobotView::of(&blue).unwrap(), Some(&mirror), &pts, &pts).unwrap().unwrap_err();
    assert!(other.contains("surround differs"), "{other}");
}

/// The card of `task` (the simulator's texture) as a bgr8 Mat, `side` px.
fn card_mat(task: &str, side: i32) -> Mat {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let catalog = eyerac::catalog::Catalog::load(&root.join("config/tasks.yml")).unwrap();
    let t = eyerac_sim::scene::pictogram::texture(catalog.task(task).unwrap(), &root.join("assets/icons")).unwrap();
    let bytes: Vec<u8> = t.data.iter().flat_map(|p| p.map(|v| v.round().clamp(0.0, 255.0) as u8)).collect();
    let m = eyerac::cvmat::view(&bytes, t.width as u32, t.height as u32, 3).unwrap().try_clone().unwrap();
    let mut out = Mat::default();
    opencv::imgproc::resize(&m, &mut out, opencv::core::Size::new(side, side), 0.0, 0.0, opencv::imgproc::INTER_AREA).unwrap();
    out
}

#[test]
fn the_card_must_show_the_cutouts_pictogram_where_it_is_placed() {
    // The user's card at 96 px; the robot sees a card at 40 px, 200 px in.
    let cut = card_mat("place", 96);
    let cutout = Cutout {
        features: Features { keypoints: opencv::core::Vector::new(), descriptors: Mat::default() },
        card: Some(BoundingBox { x: 0.0, y: 0.0, width: 96.0, height: 96.0, ..BoundingBox::default() }),
        colour: Some(cut),
        card_quad: None,
    };
    let at = |x: f64, y: f64| [40.0 / 96.0, 0.0, x, 0.0, 40.0 / 96.0, y, 0.0, 0.0, 1.0];
    let robot_with = |task: &str| {
        let mut robot = Mat::new_rows_cols_with_default(480, 640, opencv::core::CV_8UC1, opencv::core::Scalar::all(90.0)).unwrap();
        let mut gray = Mat::default();
        opencv::imgproc::cvt_color_def(&card_mat(task, 40), &mut gray, opencv::imgproc::COLOR_BGR2GRAY).unwrap();
        let mut roi = Mat::roi_mut(&mut robot, opencv::core::Rect::new(200, 120, 40, 40)).unwrap();
        gray.copy_to(&mut roi).unwrap();
        robot
    };
    let min = MatcherConfig::default().icon_min_correlation;
    let same = icon_correlation(&cutout, &robot_with("place"), &at(200.0, 120.0)).unwrap().unwrap();
    assert!(same > 0.8, "the same pictogram, placed right: {same}");
    // The same card where a homography fitted to another card's frame would
    // put it — half a card off — does not line up.
    let off = icon_correlation(&cutout, &robot_with("place"), &at(220.0, 120.0)).unwrap().unwrap();
    assert!(off < min, "half a card off: {off}");
    // Pictograms of other shapes; at the robot's resolution some others
    // (drink, eat, scratch: a dark blob in the middle) correlate about as
    // well as the same one would (docs/matcher.md).
    for other in ["stop", "hand-over", "fill-cup"] {
        let c = icon_correlation(&cutout, &robot_with(other), &at(200.0, 120.0)).unwrap().unwrap();
        assert!(c < min, "{other}: {c}");
    }
    // Placed on plain background: nothing to compare, said so.
    let blank = Mat::new_rows_cols_with_default(480, 640, opencv::core::CV_8UC1, opencv::core::Scalar::all(90.0)).unwrap();
    assert!(icon_correlation(&cutout, &blank, &at(200.0, 120.0)).unwrap().unwrap_err().contains("flat"));
}

/// Robot frame 0 of a scenario and its truth.
fn robot_truth(path: &str) -> (Mat, eyerac_sim::scene::truth::FrameTruth) {
    use eyerac_sim::scene::scenario::{Scenario, repo_root_of};
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").join(path);
    let s = Scenario::load(&path, &repo_root_of(&path)).unwrap();
    let r = s.render_robot(0, 0.0).unwrap();
    let colour = eyerac::cvmat::view(&r.color_bgr, s.rgbd.color.width, s.rgbd.color.height, 3).unwrap().try_clone().unwrap();
    let mut g = Mat::default();
    opencv::imgproc::cvt_color_def(&colour, &mut g, opencv::imgproc::COLOR_BGR2GRAY).unwrap();
    (g, r.truth)
}

/// The largest distance between a found card's corners and the true ones.
fn corner_error(found: &card::Quad, truth: &[[f64; 2]; 4]) -> f64 {
    found.iter().zip(truth).map(|(f, t)| (f.0 as f64 - t[0]).hypot(f.1 as f64 - t[1])).fold(0.0, f64::max)
}

#[test]
fn cards_are_found_by_their_frame_where_the_robot_sees_them() {
    // SU1's robot view: the cup's card on a dark cup (its frame's outer
    // edge lost in the cup), the bottle's on blue, the fork's on the table,
    // each ~35 px wide.
    let (gray, truth) = robot_truth("scenarios/su1.yml");
    let mut found = 0;
    for p in truth.pictograms.iter().filter(|p| p.fully_in_view) {
        let (b, t) = (p.bbox.unwrap(), p.corners_px.unwrap());
        let roi = opencv::core::Rect::new(b[0] as i32 - 20, b[1] as i32 - 20, b[2] as i32 + 40, b[3] as i32 + 40);
        let cards = card::find_cards(&gray, roi).unwrap();
        assert_eq!(cards.len(), 1, "{}: {cards:?}", p.object_id);
        // Upright cards: found in the truth's corner order, within 2 px.
        let e = corner_error(&cards[0], &t);
        assert!(e < 2.0, "{}: corners {:?}, true {t:?} ({e:.1} px off)", p.object_id, cards[0]);
        found += 1;
    }
    assert_eq!(found, 3);
    // A card cut by the region's border, or under 10 px inside: none.
    let cup = truth.pictograms.iter().find(|p| p.object_id == "cup-1").unwrap().bbox.unwrap();
    let half = opencv::core::Rect::new(cup[0] as i32 + cup[2] as i32 / 2, cup[1] as i32 - 10, 60, cup[3] as i32 + 20);
    assert!(card::find_cards(&gray, half).unwrap().is_empty());
    let mut small = Mat::default();
    opencv::imgproc::resize(&gray, &mut small, opencv::core::Size::new(160, 120), 0.0, 0.0, opencv::imgproc::INTER_AREA).unwrap();
    assert!(card::find_cards(&small, opencv::core::Rect::new(0, 0, 160, 120)).unwrap().is_empty());
    // Regions outside the image or empty: none, no error.
    assert!(card::find_cards(&gray, opencv::core::Rect::new(700, 500, 50, 50)).unwrap().is_empty());
    assert!(card::find_cards(&Mat::default(), opencv::core::Rect::new(0, 0, 50, 50)).unwrap().is_empty());
}

/// A plain gray robot image (640×480) with the card of `task`, `side` px,
/// at `at`, blurred as the robot's optics blur.
fn robot_with_card(task: &str, side: i32, at: (i32, i32)) -> Mat {
    let mut card = Mat::default();
    opencv::imgproc::cvt_color_def(&card_mat(task, side), &mut card, opencv::imgproc::COLOR_BGR2GRAY).unwrap();
    let mut robot = Mat::new_rows_cols_with_default(480, 640, opencv::core::CV_8UC1, opencv::core::Scalar::all(90.0)).unwrap();
    card.copy_to(&mut Mat::roi_mut(&mut robot, opencv::core::Rect::new(at.0, at.1, side, side)).unwrap()).unwrap();
    let mut blurred = Mat::default();
    opencv::imgproc::gaussian_blur_def(&robot, &mut blurred, opencv::core::Size::new(3, 3), 0.8).unwrap();
    blurred
}

/// The square card's true corners at `at`, `side` px.
fn square(at: (i32, i32), side: i32) -> [[f64; 2]; 4] {
    let (x, y, s) = (at.0 as f64, at.1 as f64, side as f64);
    [[x, y], [x + s, y], [x + s, y + s], [x, y + s]]
}

#[test]
fn a_small_card_in_a_large_region_is_found_tile_by_tile() {
    // A 36 px card in the whole 640×480 image, or in a near object's large
    // box: scaled as one region its frame is 2–3 px, found in tiles.
    // (Within 3 px: this synthetic card, resized to 36 px, is found 2.5 px
    // off at a tile's scale whatever the finder's rules; SU1's rendered
    // cards within 2, cards_are_found_by_their_frame_where_the_robot_sees_them.)
    let robot = robot_with_card("drink", 36, (301, 203));
    let truth = square((301, 203), 36);
    for found in [card::find_cards_in_image(&robot).unwrap(), card::find_cards_tiled(&robot, opencv::core::Rect::new(150, 100, 400, 320)).unwrap()] {
        assert_eq!(found.len(), 1, "{found:?}");
        let e = corner_error(&found[0], &truth);
        assert!(e < 3.0, "corners {:?} ({e:.1} px off)", found[0]);
    }
    // A card larger than a tile is found in the region itself (its quad
    // turned by ~1° off the rounded inner corners: 6 px at 200 px).
    let robot = robot_with_card("pick", 200, (200, 150));
    let found = card::find_cards_in_image(&robot).unwrap();
    assert_eq!(found.len(), 1, "{found:?}");
    assert!(corner_error(&found[0], &square((200, 150), 200)) < 8.0, "{found:?}");
}

#[test]
fn a_card_whose_frame_thresholds_broken_is_found_in_the_ink_closed() {
    // A frame's stroke blurred thin at one place (a world frame rendered at
    // half scale, dim light): thresholded, it has a gap and the hole inside
    // the frame leaks out. The cutout's card is sought again in the ink
    // closed; the robot's around a box likewise.
    let side = 120;
    let mut card = Mat::default();
    opencv::imgproc::cvt_color_def(&card_mat("drink", side), &mut card, opencv::imgproc::COLOR_BGR2GRAY).unwrap();
    let white = *card.at_2d::<u8>(side / 2, side / 7).unwrap() as f64;
    // Across the top stroke (1.5–8.5 % of the side), 2 px wide, in the card's white.
    let stroke_end = ((eyerac::card::FRAME_INSET + eyerac::card::FRAME_STROKE) / 100.0 * side as f64).ceil() as i32 + 1;
    opencv::imgproc::rectangle(&mut card, opencv::core::Rect::new(side / 3, 0, 2, stroke_end), opencv::core::Scalar::all(white), -1, opencv::imgproc::LINE_8, 0).unwrap();
    let at = (40, 30);
    // On a surface as light as the card's white: the leak reaches it.
    let mut user = Mat::new_rows_cols_with_default(200, 200, opencv::core::CV_8UC1, opencv::core::Scalar::all(white)).unwrap();
    card.copy_to(&mut Mat::roi_mut(&mut user, opencv::core::Rect::new(at.0, at.1, side, side)).unwrap()).unwrap();
    let pictogram = bbox("drink", at.0 as f32, at.1 as f32, side as f32, side as f32);
    let region = opencv::core::Rect::new(20, 10, 160, 160);
    let as_thresholded = card::find_cards(&user, region).unwrap();
    assert!(as_thresholded.is_empty(), "the gap leaks the frame's hole as thresholded: {as_thresholded:?} (white {white})");
    let truth = square(at, side);
    let found = card_in_cutout(&user, &pictogram).unwrap().expect("found in the ink closed");
    assert!(corner_error(&found, &truth) < 0.05 * side as f64, "{found:?}");
    let near = cards_near_box(&user, &pictogram).unwrap();
    assert_eq!(near.len(), 1, "{near:?}");
    assert!(corner_error(&near[0], &truth) < 0.05 * side as f64, "{near:?}");
}

#[test]
fn cards_the_robot_sees_on_generated_tables_are_found_by_their_frame() {
    // The first 30 tables of the tune range (config/seeds.yml), as the
    // random-scene benchmark generates them; `eyerac-eval card-finder`
    // prints the same by size, slant and light. Measured there when this
    // test was written: around the boxes 86.7 %, in the whole image 92.0 %,
    // 7 spurious quads, the user 88.2 % (as `card_in_cutout` finds it; 84.7
    // when it wanted a quad of half the pictogram's box) —
    // before the convex hull, the stroke sampled across its width and large
    // boxes searched in tiles: 82.7 %, 81.3 % and 1 quad. Searched again
    // in the ink closed where none was found: around the boxes 88.0 %, the
    // user 90.6 % (the rest as before).
    use eyerac_evaluation::card_finder::{cards_of_case, found_pct};
    use eyerac_sim::scene::random_case::random_case;
    use eyerac_sim::scene::scenario::Scenario;
    use eyerac_sim::scene::spec::{ObjectLibrary, SceneSpec};
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").canonicalize().unwrap();
    let reg = eyerac_sim::seeds::SeedRegistry::load(&root.join("config/seeds.yml")).unwrap();
    let range = reg.range("random-scenes-tune").unwrap();
    let photos = reg.photos_for(&range).to_vec();
    let (catalog, objects) = (root.join("config/tasks.yml"), root.join("scenes/objects.yml"));
    let cat = eyerac::catalog::Catalog::load(&catalog).unwrap();
    let lib = ObjectLibrary::load(&objects).unwrap();
    let templates = vec![SceneSpec::load(&root.join("scenes/kitchen-a.yml")).unwrap(), SceneSpec::load(&root.join("scenes/kitchen-b.yml")).unwrap()];
    let dir = std::env::temp_dir().join(format!("eyerac-card-finder-{}", std::process::id()));
    let (mut cards, mut spurious) = (Vec::new(), 0);
    for k in 0..30 {
        let seed = range.seed("random-scenes-tune", k).unwrap();
        let mut case = random_case(seed, &templates, &lib, &cat, &photos, false, 1);
        let path = case.write(&dir.join(k.to_string()), &catalog, &objects).unwrap();
        let mut s = Scenario::load(&path, &root).unwrap();
        s.render_scale = 0.5; // the embedded dataflow's user frames
        let found = cards_of_case(&s).unwrap();
        spurious += found.robot_spurious;
        cards.extend(found.cards);
    }
    std::fs::remove_dir_all(&dir).ok();
    let pct = |v| found_pct(&cards, v).unwrap();
    assert!(cards.iter().filter(|c| c.view == "robot-box").count() >= 60, "{} cards", cards.len());
    assert!(pct("robot-box") >= 87.5, "around their boxes: {:.1} %", pct("robot-box"));
    assert!(pct("robot-image") >= 90.0, "in the whole image: {:.1} %", pct("robot-image"));
    assert!(pct("user") >= 90.0, "the user's: {:.1} %", pct("user"));
    assert!(spurious <= 10, "{spurious} quads where no card is");
    // Found cards are placed: corners within a tenth of the card's side
    // for all but a few (a slanted card's quad is now and then fitted off:
    // its face and surround then refuse; 9 of 209 when this was written).
    let found: Vec<_> = cards.iter().filter(|c| c.found).collect();
    let off: Vec<_> = found.iter().filter(|c| c.corner_err_px.unwrap() > 0.1 * c.side_px + 1.0).collect();
    assert!(off.len() * 12 <= found.len(), "{} of {} found cards placed off: {off:?}", off.len(), found.len());
}

#[test]
fn no_card_is_found_where_there_is_none() {
    // SU3.2's robot view has no pictogram: its books, boxes and lamps are
    // no cards, nor is a flat image.
    let (gray, truth) = robot_truth("scenarios/su3-2.yml");
    assert!(truth.pictograms.iter().all(|p| p.bbox.is_none()));
    let all = opencv::core::Rect::new(0, 0, gray.cols(), gray.rows());
    assert_eq!(card::find_cards(&gray, all).unwrap(), Vec::<card::Quad>::new());
    // Nor where the ink is closed (gaps in a frame's stroke filled).
    assert_eq!(card::find_cards_tiled_by(&gray, all, card::Ink::Closed).unwrap(), Vec::<card::Quad>::new());
    let flat = Mat::new_rows_cols_with_default(480, 640, opencv::core::CV_8UC1, opencv::core::Scalar::all(128.0)).unwrap();
    assert!(card::find_cards(&flat, all).unwrap().is_empty());
}

#[test]
fn a_card_found_by_its_frame_decides_and_is_placed_exactly() {
    let cfg = MatcherConfig::default();
    let (_, truth) = robot_truth("scenarios/su1.yml");
    // SU1: the cup's looks, seldom sent by matches alone (their 4–8 inliers
    // place the card off the card), are sent by the card's frame, and the
    // card handed to the localizer is the true one within 2 px.
    let (robot, looks) = su_case("scenarios/su1.yml", 9);
    let no_frames = MatcherConfig { card_min_face: 0.0, ..cfg.clone() };
    let (mut cups, mut by_matches, mut doubted) = (0, 0, 0);
    for look in looks.iter().filter(|l| l.object_id == "cup-1") {
        by_matches += decide(&no_frames, look, &robot, 0).0.is_some() as usize;
        let (got, d) = decide(&cfg, look, &robot, 0);
        // A card in doubt (its surround over `card_sure_surround`) that the
        // cup's matches do not confirm sends nothing: one look, at 0.22.
        if got.is_none() && d.object.as_ref().is_err_and(|why| why.contains("is in doubt")) {
            doubted += 1;
            continue;
        }
        assert_eq!(got.as_deref(), Some("cup-1"), "{d:?}");
        let t = truth.pictograms.iter().find(|p| p.object_id == "cup-1").unwrap().corners_px.unwrap();
        let q = d.card.unwrap().map(|p| (p[0], p[1]));
        assert!(corner_error(&q, &t) < 2.0, "card {q:?}, true {t:?}");
        cups += 1;
    }
    assert!(cups >= 2 && cups + doubted >= 3 && by_matches < cups && doubted <= 1, "{cups} cup looks sent, {doubted} in doubt, {by_matches} sent by matches alone");
    // The fork's card stands at its foot, half out of the fork's box: the
    // paper's ≥ 5 matches are counted on the box grown to hold its card
    // (the white fork alone gives 1–4).
    let forks: Vec<_> = looks.iter().filter(|l| l.object_id == "fork-1").map(|l| decide(&cfg, l, &robot, 0).0).collect();
    assert!(forks.len() >= 3 && forks.iter().filter(|g| g.as_deref() == Some("fork-1")).count() >= 2 && forks.iter().all(|g| g.as_deref().is_none_or(|id| id == "fork-1")), "{forks:?}");
    // One card on three objects: every send is the object looked at; a
    // look whose own card cannot be used is refused, not given to the
    // object whose surround comes nearest.
    let (robot, looks) = su_case("scenarios/same-pictogram.yml", 12);
    let mut sent = 0;
    for look in &looks {
        let (got, d) = decide(&cfg, look, &robot, 0);
        if let Some(id) = got {
            assert_eq!(id, look.object_id, "{d:?}");
            sent += 1;
        }
    }
    assert!(sent >= 6, "same-pictogram: {sent} of {} sent", looks.len());
    // SU2 (no box of the task's class): in the wild, by the card, right.
    let (robot, looks) = su_case("scenarios/su2.yml", 6);
    let mut wild = 0;
    for look in &looks {
        let (got, d) = decide(&cfg, look, &robot, 0);
        if let Some(id) = got {
            assert_eq!((id.as_str(), d.method), (look.object_id.as_str(), Some(MatchMethod::InTheWild)), "{d:?}");
            wild += 1;
        }
    }
    assert!(wild >= 2, "SU2: {wild} of {} sent", looks.len());
}

/// SU1's first cup look, and its robot frame with a copy of the cup's box
/// and 30 px around it pasted 300 px right and 150 px up, its card painted
/// over where `hide_card` (a twin whose card the robot cannot see): the
/// cutout, the cup's box index, the frame with the copy, and the copy's
/// box (not added to the detections: each test says what the detector saw).
fn su1_cup_and_a_copy(cfg: &MatcherConfig, hide_card: bool) -> (Cutout, Vec<String>, usize, Mat, eval::OracleRobot, BoundingBox) {
    su1_cup_and_a_copy_coloured(cfg, hide_card, false)
}

/// As `su1_cup_and_a_copy`, the copy's colours turned (blue for red)
/// where `recolour`: another cup of another colour.
fn su1_cup_and_a_copy_coloured(cfg: &MatcherConfig, hide_card: bool, recolour: bool) -> (Cutout, Vec<String>, usize, Mat, eval::OracleRobot, BoundingBox) {
    let (robot, looks) = su_case("scenarios/su1.yml", 1);
    let look = &looks[0];
    let c = cutout_of_image(cfg, &look.cutout, Some(&look.card)).unwrap();
    let cup = robot.object_ids.iter().position(|id| id == "cup-1").unwrap();
    let b = robot.detections.boxes[cup].clone();
    let mut img = robot.frames[0].clone();
    let region = opencv::core::Rect::new(b.x as i32 - 30, b.y as i32 - 30, b.width as i32 + 60, b.height as i32 + 60);
    let mut src = Mat::roi(&robot.frames[0], region).unwrap().try_clone().unwrap();
    if hide_card {
        let (_, truth) = robot_truth("scenarios/su1.yml");
        let card = truth.pictograms.iter().find(|p| p.object_id == "cup-1").unwrap().bbox.unwrap();
        let hide = opencv::core::Rect::new(card[0] as i32 - region.x - 2, card[1] as i32 - region.y - 2, card[2] as i32 + 4, card[3] as i32 + 4);
        opencv::imgproc::rectangle(&mut src, hide, opencv::core::Scalar::new(60.0, 60.0, 160.0, 0.0), -1, opencv::imgproc::LINE_8, 0).unwrap();
    }
    if recolour {
        let mut turned = Mat::default();
        opencv::imgproc::cvt_color_def(&src, &mut turned, opencv::imgproc::COLOR_BGR2RGB).unwrap();
        src = turned;
    }
    let (dx, dy) = (300, -150);
    let mut dst = Mat::roi_mut(&mut img, opencv::core::Rect::new(region.x + dx, region.y + dy, region.width, region.height)).unwrap();
    src.copy_to(&mut dst).unwrap();
    let copy = BoundingBox { x: b.x + dx as f32, y: b.y + dy as f32, ..b };
    (c, look.allowed.clone(), cup, img, robot, copy)
}

#[test]
fn a_card_alike_on_another_object_is_no_send() {
    // The same card on two boxes whose surrounds differ by less than the
    // margin: refused, naming both. Built from SU1's cup look against a
    // robot image holding two copies of the cup's card region.
    let cfg = MatcherConfig::default();
    let (c, allowed, cup, img, robot, copy) = su1_cup_and_a_copy(&cfg, false);
    let mut dets = robot.detections.clone();
    dets.boxes.push(copy);
    dets.class_ids.push(dets.class_ids[cup]);
    let d = find_object(&cfg, &c, &allowed, &img, &dets, None).unwrap();
    let why = d.object.unwrap_err();
    assert!(why.contains("two cards alike"), "{why}");
    // Alone (the copy removed from the boxes), the cup is sent.
    let d = find_object(&cfg, &c, &allowed, &robot.frames[0], &robot.detections, None).unwrap();
    assert_eq!(d.object, Ok(cup));
}

#[test]
fn a_card_alike_on_an_object_the_detector_missed_is_no_send_either() {
    // The meant object may be one the robot's detector missed, or whose
    // card lies outside every box searched: a card alike anywhere in the
    // view is a rival. SU1's cup region copied into the image, no box given.
    let cfg = MatcherConfig::default();
    let (c, allowed, _, img, robot, _) = su1_cup_and_a_copy(&cfg, false);
    let d = find_object(&cfg, &c, &allowed, &img, &robot.detections, None).unwrap();
    let why = d.object.unwrap_err();
    assert!(why.contains("two cards alike") && why.contains("on a card at"), "{why}");
}

/// The best face (any turn) of the cards found by their frame in `roi` of
/// the robot image against the cutout's card.
fn best_face_in(c: &Cutout, robot_bgr: &Mat, roi: opencv::core::Rect) -> f64 {
    let mut g = Mat::default();
    opencv::imgproc::cvt_color_def(robot_bgr, &mut g, opencv::imgproc::COLOR_BGR2GRAY).unwrap();
    let cq = c.card_quad.unwrap();
    card::find_cards(&g, roi)
        .unwrap()
        .iter()
        .flat_map(|q| (0..4).filter_map(|t| card::perspective(&cq, &card::turned(q, t))))
        .filter_map(|h| icon_correlation(c, &g, &h).unwrap().ok())
        .fold(f64::MIN, f64::max)
}

#[test]
fn a_card_alike_seen_too_poorly_to_be_chosen_still_stops_the_decision() {
    // A false send at random-scenes-tune 3000010 (trained boxes): two
    // twins' cards, the one looked at seen worse by the robot (face 0.86,
    // under card_min_face): read as another pictogram, it let the other
    // twin be sent. SU1's cup region copied, half the copy's card in shadow.
    let cfg = MatcherConfig::default();
    let (c, allowed, cup, mut img, robot, copy) = su1_cup_and_a_copy(&cfg, false);
    let (_, truth) = robot_truth("scenarios/su1.yml");
    let card = truth.pictograms.iter().find(|p| p.object_id == "cup-1").unwrap().bbox.unwrap();
    let (dx, dy) = ((copy.x - robot.detections.boxes[cup].x) as i32, (copy.y - robot.detections.boxes[cup].y) as i32);
    let r = opencv::core::Rect::new(card[0] as i32 + dx - 3, card[1] as i32 + dy - 3, card[2] as i32 + 6, card[3] as i32 + 6);
    // The left half of the copy's card in shadow.
    let half = opencv::core::Rect::new(r.x, r.y, r.width / 2, r.height);
    let lit = Mat::roi(&img, half).unwrap().try_clone().unwrap();
    let mut shaded = Mat::default();
    lit.convert_to(&mut shaded, -1, 0.55, 0.0).unwrap();
    shaded.copy_to(&mut Mat::roi_mut(&mut img, half).unwrap()).unwrap();
    let face = best_face_in(&c, &img, opencv::core::Rect::new(r.x - 20, r.y - 20, r.width + 40, r.height + 40));
    assert!(face >= cfg.card_rival_face && face < cfg.card_min_face, "the copy's card face {face:.2}");
    let mut with_box = robot.detections.clone();
    with_box.boxes.push(copy);
    with_box.class_ids.push(with_box.class_ids[cup]);
    for dets in [&robot.detections, &with_box] {
        let why = find_object(&cfg, &c, &allowed, &img, dets, None).unwrap().object.unwrap_err();
        assert!(why.contains("two cards alike"), "{why}");
    }
    // Rivals held to the chooser's face, the shaded twin's card is no
    // rival and the wrong cup goes: the case the rule is for.
    let lax = MatcherConfig { card_rival_face: cfg.card_min_face, ..cfg.clone() };
    assert_eq!(find_object(&lax, &c, &allowed, &img, &robot.detections, None).unwrap().object, Ok(cup));
}

#[test]
fn a_twin_of_the_chosen_object_whose_card_the_robot_cannot_see_is_no_send() {
    // Two mugs alike: the one looked at may be the one whose card is hidden
    // from the robot. SU1's cup region copied, its card painted over, and a
    // box of the same class given for the copy.
    let cfg = MatcherConfig::default();
    let (c, allowed, cup, img, robot, copy) = su1_cup_and_a_copy(&cfg, true);
    let mut dets = robot.detections.clone();
    dets.boxes.push(copy);
    dets.class_ids.push(dets.class_ids[cup]);
    let d = find_object(&cfg, &c, &allowed, &img, &dets, None).unwrap();
    let why = d.object.unwrap_err();
    assert!(why.contains("shows no card the robot can see"), "{why}");
    // A box of another class there instead: the cup is sent.
    let other = (0..dets.class_ids.len()).map(|i| dets.class_ids[i]).find(|&k| k != dets.class_ids[cup]).unwrap();
    *dets.class_ids.last_mut().unwrap() = other;
    dets.boxes.last_mut().unwrap().label = "other".into();
    assert_eq!(find_object(&cfg, &c, &allowed, &img, &dets, None).unwrap().object, Ok(cup));
}

#[test]
fn a_twin_unlike_the_chosen_object_in_the_robots_image_does_not_refuse_it() {
    // A cup of another colour whose card the robot cannot see: the user's
    // view shows the chosen cup's colour around the card, so that one is
    // not the one looked at. An identical copy still refuses (above).
    let cfg = MatcherConfig::default();
    assert!(cfg.twin_min_unlikeness > 0.0, "the look rule is on by default");
    let (c, allowed, cup, img, robot, copy) = su1_cup_and_a_copy_coloured(&cfg, true, true);
    let mut dets = robot.detections.clone();
    dets.boxes.push(copy);
    dets.class_ids.push(dets.class_ids[cup]);
    assert_eq!(find_object(&cfg, &c, &allowed, &img, &dets, None).unwrap().object, Ok(cup));
    // With the rule off, the same twin refuses.
    let off = MatcherConfig { twin_min_unlikeness: 0.0, ..cfg };
    let why = find_object(&off, &c, &allowed, &img, &dets, None).unwrap().object.unwrap_err();
    assert!(why.contains("shows no card the robot can see"), "{why}");
}

#[test]
fn the_cutouts_features_beside_the_robot_side_or_ahead_decide_as_one_thread_does() {
    // The operator's paths (find_object_in_image, the cutout's features
    // detected beside the robot side or described ahead) must take exactly
    // the decision of the stage-after-stage path, sends and refusals alike:
    // cards decided, matches decided, in the wild, a taken box, masking.
    let masked = MatcherConfig { mask_pictogram: true, ..MatcherConfig::default() };
    let mut sent = 0;
    for (path, n) in [("scenarios/su1.yml", 4), ("scenarios/same-pictogram.yml", 3), ("scenarios/su3-1.yml", 2), ("scenarios/su2.yml", 2)] {
        let (robot, looks) = su_case(path, n);
        for cfg in [MatcherConfig::default(), masked.clone()] {
            for look in &looks {
                for exclude in [None, Some(0)] {
                    let c = cutout_of_image(&cfg, &look.cutout, Some(&look.card)).unwrap();
                    let one = find_object(&cfg, &c, &look.allowed, &robot.frames[0], &robot.detections, exclude).unwrap();
                    let two = find_object_in_image(&cfg, &look.cutout, None, Some(&look.card), &look.allowed, &robot.frames[0], &robot.detections, exclude).unwrap();
                    assert_eq!(one, two, "{path}, {}", look.object_id);
                    // Its features described ahead (during the dwell): the same again.
                    let ahead = describe_cutout(&cfg, &look.cutout).unwrap();
                    let three = find_object_in_image(&cfg, &look.cutout, Some(&ahead), Some(&look.card), &look.allowed, &robot.frames[0], &robot.detections, exclude).unwrap();
                    assert_eq!(one, three, "{path}, {} described ahead", look.object_id);
                    sent += usize::from(one.object.is_ok());
                }
            }
        }
    }
    assert!(sent >= 8, "only {sent} sends compared");
}

#[test]
fn every_catalog_pictogram_is_told_apart_from_every_other_by_its_face() {
    // A catalog lint as much as a test: the card found by its frame sends
    // where its pictogram correlates ≥ card_min_face with the cutout's, at
    // any of four turns. Every pair of framed catalog pictograms, the
    // user's at 96 px and the robot's at 36 px (blurred as a far camera
    // sees it), must fall under that, and each must pass against itself.
    // A new task whose pictogram is too like an existing one fails here.
    let cfg = MatcherConfig::default();
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let catalog = eyerac::catalog::Catalog::load(&root.join("config/tasks.yml")).unwrap();
    let framed: Vec<&str> = catalog.tasks.iter().filter(|t| t.pictogram.frame.as_deref() != Some("stop")).map(|t| t.name.as_str()).collect();
    assert!(framed.len() >= 8, "{framed:?}");
    let robot_with = |task: &str| {
        let mut robot = Mat::new_rows_cols_with_default(480, 640, opencv::core::CV_8UC1, opencv::core::Scalar::all(90.0)).unwrap();
        let mut g = Mat::default();
        opencv::imgproc::cvt_color_def(&card_mat(task, 36), &mut g, opencv::imgproc::COLOR_BGR2GRAY).unwrap();
        g.copy_to(&mut Mat::roi_mut(&mut robot, opencv::core::Rect::new(300, 200, 36, 36)).unwrap()).unwrap();
        let mut blurred = Mat::default();
        opencv::imgproc::gaussian_blur_def(&robot, &mut blurred, opencv::core::Size::new(3, 3), 0.8).unwrap();
        blurred
    };
    let mut worst_other: (f64, &str, &str) = (f64::MIN, "", "");
    for user in &framed {
        let cut = card_mat(user, 96);
        let mut cut_gray = Mat::default();
        opencv::imgproc::cvt_color_def(&cut, &mut cut_gray, opencv::imgproc::COLOR_BGR2GRAY).unwrap();
        let card = BoundingBox { x: 0.0, y: 0.0, width: 96.0, height: 96.0, ..BoundingBox::default() };
        // The whole cutout is the card: its frame found inside it.
        let mut padded = Mat::default();
        opencv::core::copy_make_border(&cut_gray, &mut padded, 16, 16, 16, 16, opencv::core::BORDER_CONSTANT, opencv::core::Scalar::all(90.0)).unwrap();
        let q = card_in_cutout(&padded, &BoundingBox { x: 16.0, y: 16.0, ..card.clone() }).unwrap().unwrap_or_else(|| panic!("{user}: frame not found in the cutout"));
        let cutout = Cutout { features: detect(cfg.detector, &cut_gray).unwrap(), card: Some(card), colour: Some(cut), card_quad: Some(q.map(|p| (p.0 - 16.0, p.1 - 16.0))) };
        for other in &framed {
            let robot = robot_with(other);
            let found = card::find_cards(&robot, opencv::core::Rect::new(280, 180, 76, 76)).unwrap();
            assert_eq!(found.len(), 1, "{other}: {found:?}");
            let best = (0..4)
                .filter_map(|t| card::perspective(&cutout.card_quad.unwrap(), &card::turned(&found[0], t)))
                .map(|h| icon_correlation(&cutout, &robot, &h).unwrap().unwrap_or(f64::MIN))
                .fold(f64::MIN, f64::max);
            if user == other {
                assert!(best >= cfg.card_min_face + 0.03, "{user} against itself: {best:.2}");
            } else if best > worst_other.0 {
                worst_other = (best, user, other);
            }
        }
    }
    // Under the face at which a card found where the matches place the
    // cutout's is read as another pictogram.
    assert!(worst_other.0 < cfg.card_other_face && cfg.card_other_face <= cfg.card_min_face - 0.05, "{} and {} correlate at {:.2}", worst_other.1, worst_other.2, worst_other.0);
}

#[test]
fn a_card_on_a_box_the_task_does_not_take_needs_its_object_to_agree_where_one_it_takes_is_in_view() {
    // The same card on two objects, one the task takes: where comparative
    // matching refuses the box the task takes, the card found in the wild
    // on a box it does not take may be the same card on another object
    // (a false send found by the random-scene benchmark:
    // scenarios/regressions/card-on-an-object-its-task-does-not-take.yml).
    let cfg = MatcherConfig::default();
    let (robot, looks) = su_case("scenarios/su1.yml", 1);
    let look = &looks[0];
    assert_eq!(look.object_id, "cup-1");
    let c = cutout_of_image(&cfg, &look.cutout, Some(&look.card)).unwrap();
    let cup = robot.object_ids.iter().position(|id| id == "cup-1").unwrap();
    let bottle = robot.object_ids.iter().position(|id| id == "bottle-1").unwrap();
    // The gate itself: the cup's card decision moved to the bottle's box
    // is refused, the bottle's own features being no cup's.
    let view = RobotView::of(&robot.frames[0]).unwrap();
    let chosen = Decision { object: Ok(bottle), method: Some(MatchMethod::InTheWild), good_matches: 5, inliers: 0, score: 0.95, card: None, surround_texture: None };
    let why = object_confirms(&cfg, &c, &view, &robot.detections, bottle, chosen).unwrap().object.unwrap_err();
    assert!(why.contains("which the task does not take") && why.contains("bottle"), "{why}");
    // Wired in: the cup detected as a book (drink does not take books).
    let mut dets = robot.detections.clone();
    let cup_class = dets.class_ids[cup];
    dets.boxes[cup].label = "book".into();
    dets.class_ids[cup] = u32::MAX;
    // No box drink takes in view: the card decides in the wild, as in SU2.
    let d = find_object(&cfg, &c, &look.allowed, &robot.frames[0], &dets, None).unwrap();
    assert_eq!((d.object.clone(), d.method), (Ok(cup), Some(MatchMethod::InTheWild)), "{d:?}");
    // A cup box in view that comparative refuses (on the bare wall): the
    // card on the "book" is sent only where the book's own features agree.
    dets.boxes.push(bbox("cup", 4.0, 4.0, 40.0, 40.0));
    dets.class_ids.push(cup_class);
    let d = find_object(&cfg, &c, &look.allowed, &robot.frames[0], &dets, None).unwrap();
    match &d.object {
        Ok(i) => assert!(*i == cup && d.inliers as usize >= cfg.surround_min_inliers, "{d:?}"),
        Err(why) => assert!(why.contains("which the task does not take"), "{why}"),
    }
}

#[test]
fn a_card_found_by_its_frame_is_refused_where_the_matches_place_the_card_on_another_box() {
    // The pick card on a fork and on a white mug; the robot finds the
    // mug's card by its frame, not the fork's, and the surrounds do not
    // tell them apart (scenarios/regressions/a-card-its-frame-finder-misses.yml).
    // A look at the fork: its matches place the card on the fork, so the
    // mug's card does not decide.
    let cfg = MatcherConfig::default();
    let (robot, looks) = su_case("scenarios/regressions/a-card-its-frame-finder-misses.yml", 9);
    let look = &looks[2];
    assert_eq!(look.object_id, "o2");
    let (chosen, d) = decide(&cfg, look, &robot, 0);
    assert_eq!(chosen, None, "{d:?}");
    let why = d.object.unwrap_err();
    assert!(why.contains("the cutout's matches place its card on box"), "{why}");
    // No look at the fork goes to another object on any robot frame (some
    // by the second clause: the matches verify on the fork, none lies off
    // the card on the mug); looks at the mug itself are still sent to it.
    for (i, look) in looks.iter().enumerate() {
        for frame in 0..robot.frames.len() {
            let (chosen, d) = decide(&cfg, look, &robot, frame);
            if look.object_id == "o2" {
                assert!(chosen.is_none() || chosen.as_deref() == Some("o2"), "look {i} at the fork, frame {frame}: {d:?}");
            }
        }
    }
    let (chosen, d) = decide(&cfg, &looks[0], &robot, 0);
    assert_eq!((looks[0].object_id.as_str(), chosen.as_deref()), ("o0", Some("o0")), "{d:?}");
}

#[test]
fn matches_landing_on_another_pictograms_card_do_not_refuse_the_card_found_by_its_frame() {
    // Every card has the same frame: the cutout's matches verify on a
    // card of another pictogram too and place the card there. Only a
    // placement showing the cutout's pictogram refuses
    // (scenarios/regressions/another-pictogram-where-the-matches-land.yml).
    let cfg = MatcherConfig::default();
    let (robot, looks) = su_case("scenarios/regressions/another-pictogram-where-the-matches-land.yml", 2);
    for look in &looks {
        assert_eq!(look.object_id, "o0");
        let (chosen, d) = decide(&cfg, look, &robot, 0);
        assert_eq!(chosen.as_deref(), Some("o0"), "{d:?}");
    }
}

#[test]
fn a_neighbours_second_box_that_holds_its_card_does_not_refuse_the_chosen_card() {
    // A trained detector boxes SU1's bottle twice, once as a cup (a class
    // the task takes); the bottle's card is read for the bottle's own box.
    // The cutout of the cup shows the bottle, its matches verify on the
    // second box, and the trained cup box is tight (none of its inliers
    // off the card): a card was found there all the same, and read — no
    // card the frame finder missed (reports/su-trained, 2026-12-23). The
    // missed-card rule one inlier laxer, as SU1's bottle verifies (5).
    let cfg = MatcherConfig { surround_min_inliers: 5, ..MatcherConfig::default() };
    let (robot, looks) = su_case("scenarios/su1.yml", 9);
    let (_, truth) = robot_truth("scenarios/su1.yml");
    let id = |name: &str| robot.object_ids.iter().position(|i| i == name).unwrap();
    let (cup, bottle) = (id("cup-1"), id("bottle-1"));
    let mut dets = robot.detections.clone();
    let card_of = |name: &str| truth.pictograms.iter().find(|p| p.object_id == name).unwrap().bbox.unwrap().map(|v| v as f32);
    let [x, y, w, h] = card_of("cup-1");
    dets.boxes[cup] = bbox(&dets.boxes[cup].label, x - 4.0, y - 4.0, w + 8.0, h + 8.0);
    // The second box looser than the first, as trained boxes come.
    let b = dets.boxes[bottle].clone();
    let (gx, gy) = (0.3 * b.width, 0.3 * b.height);
    dets.boxes.push(bbox(&dets.boxes[cup].label, b.x - gx, b.y - gy, b.width + 2.0 * gx, b.height + 2.0 * gy));
    dets.class_ids.push(u32::MAX);
    let second = dets.boxes.len() - 1;
    // The bottle's card hidden: a card the frame finder cannot find.
    let mut hidden = robot.frames[0].clone();
    let [bx, by, bw, bh] = card_of("bottle-1");
    opencv::imgproc::rectangle(
        &mut hidden,
        opencv::core::Rect::new(bx as i32 - 2, by as i32 - 2, bw as i32 + 4, bh as i32 + 4),
        opencv::core::Scalar::new(60.0, 60.0, 160.0, 0.0),
        -1,
        opencv::imgproc::LINE_8,
        0,
    )
    .unwrap();
    let (mut sent, mut doubted, mut refused_hidden) = (0, 0, 0);
    let cup_looks: Vec<_> = looks.iter().filter(|l| l.object_id == "cup-1").collect();
    for look in &cup_looks {
        let c = cutout_of_image(&cfg, &look.cutout, Some(&look.card)).unwrap();
        let d = find_object(&cfg, &c, &look.allowed, &robot.frames[0], &dets, None).unwrap();
        let h = find_object(&cfg, &c, &look.allowed, &hidden, &dets, None).unwrap();
        if d.object == Ok(cup) {
            sent += 1;
        }
        doubted += d.object.as_ref().is_err_and(|why| why.contains("is in doubt")) as usize;
        // Refused because the matches verify on the bottle, or, earlier,
        // because the cup's card is in doubt and its box does not confirm it.
        if h.object.as_ref().is_err_and(|why| why.contains(&format!("verify on box {second}")) || why.contains("is in doubt")) {
            refused_hidden += 1;
        }
    }
    // Every look sent with the bottle's card in view but one at most whose
    // card is in doubt (SU1's cup at 0.22, its box 4 inliers); hidden, the
    // look whose tight cup box holds no inlier off its card is refused.
    assert_eq!(sent + doubted, cup_looks.len(), "{sent} of {} cup looks sent, {doubted} in doubt", cup_looks.len());
    assert!(doubted <= 1, "{doubted} cup looks in doubt");
    assert!(cup_looks.len() >= 3 && refused_hidden >= 1, "{refused_hidden} refused with the bottle's card hidden");
}

#[test]
fn a_second_box_around_the_chosen_object_does_not_refuse_its_card() {
    // A trained detector boxes one object twice (class-aware NMS keeps a
    // cup and a larger box around it): the cutout's matches verify on the
    // second box too, where no card is found (the card is the first box's),
    // yet it is the same object. Seen in every refusal of the trained
    // detectors' SU1 run through dora (reports/su-trained).
    let cfg = MatcherConfig::default();
    let (robot, looks) = su_case("scenarios/su1.yml", 9);
    let cup = robot.object_ids.iter().position(|id| id == "cup-1").unwrap();
    let mut dets = robot.detections.clone();
    let b = dets.boxes[cup].clone();
    let (gx, gy) = (0.15 * b.width, 0.15 * b.height);
    dets.boxes.push(bbox(&b.label, b.x - gx, b.y - gy, b.width + 2.0 * gx, b.height + 2.0 * gy));
    dets.class_ids.push(dets.class_ids[cup]);
    // The same box under another class id (named as the task takes it):
    // the twin rule (same class) leaves it to the missed-card rule.
    let mut other_id = dets.clone();
    *other_id.class_ids.last_mut().unwrap() = u32::MAX;
    let mut sent = 0;
    for look in looks.iter().filter(|l| l.object_id == "cup-1") {
        let c = cutout_of_image(&cfg, &look.cutout, Some(&look.card)).unwrap();
        let alone = find_object(&cfg, &c, &look.allowed, &robot.frames[0], &robot.detections, None).unwrap();
        // Sent to one of the cup's boxes wherever it was sent alone.
        if alone.object == Ok(cup) {
            for dets in [&dets, &other_id] {
                let twice = find_object(&cfg, &c, &look.allowed, &robot.frames[0], dets, None).unwrap();
                assert!(matches!(twice.object, Ok(i) if i == cup || i == dets.boxes.len() - 1), "{twice:?}");
            }
            sent += 1;
        }
    }
    assert!(sent >= 2, "{sent} cup looks sent");
}

#[test]
fn a_card_two_boxes_cover_alike_sends_neither_object() {
    // The place card at a white mug's edge (o1), seen nearly edge-on; the
    // juice bottle (o3) beside and behind it covers a little more of the
    // card than the mug's box does. Boxes alone do not say which object
    // carries it (scenarios/regressions/a-card-on-two-boxes-alike.yml).
    let (robot, looks) = su_case("scenarios/regressions/a-card-on-two-boxes-alike.yml", 12);
    let at_mug: Vec<&eval::Look> = looks.iter().filter(|l| l.object_id == "o1").collect();
    assert!(!at_mug.is_empty());
    let uncontested = MatcherConfig { card_contest_share: 0.0, ..MatcherConfig::default() };
    let (mut to_bottle_without, mut refused) = (0, 0);
    for look in &at_mug {
        for frame in 0..robot.frames.len() {
            let (chosen, d) = decide(&MatcherConfig::default(), look, &robot, frame);
            assert!(chosen.is_none() || chosen.as_deref() == Some("o1"), "a look at the mug sent to {chosen:?}: {d:?}");
            if d.object.as_ref().is_err_and(|why| why.contains("the card lies on box 3 and box 1 alike")) {
                refused += 1;
            }
            if decide(&uncontested, look, &robot, frame).0.as_deref() == Some("o3") {
                to_bottle_without += 1;
            }
        }
    }
    // The rule is what refuses them: without it they go to the bottle.
    assert!(to_bottle_without > 0 && refused >= to_bottle_without, "{to_bottle_without} sent to the bottle without the rule, {refused} refused by it");
}

#[test]
fn two_cards_alike_on_twin_lamps_are_told_apart_by_the_lamps_own_features() {
    // Two identical lamps (o0, o4), a switch-light card on each, both seen
    // by the robot about as large; their surrounds are within the card
    // margin (scenarios/regressions/two-cards-alike-on-twin-lamps.yml).
    let (robot, looks) = su_case("scenarios/regressions/two-cards-alike-on-twin-lamps.yml", 12);
    // Its own rule alone: the surround's texture (below) decides some of these too.
    let by_features = MatcherConfig { card_texture_min: 0.0, ..MatcherConfig::default() };
    let never_apart = MatcherConfig { card_alike_seen_ratio: 0.0, ..by_features.clone() };
    let (mut sent, mut sent_without) = (0, 0);
    for look in looks.iter().filter(|l| l.object_id == "o0" || l.object_id == "o4") {
        for frame in 0..robot.frames.len() {
            let (chosen, d) = decide(&MatcherConfig::default(), look, &robot, frame);
            assert!(chosen.is_none() || chosen.as_deref() == Some(look.object_id.as_str()), "a look at {} sent to {chosen:?}: {d:?}", look.object_id);
            let (chosen, d) = decide(&by_features, look, &robot, frame);
            assert!(chosen.is_none() || chosen.as_deref() == Some(look.object_id.as_str()), "a look at {} sent to {chosen:?}: {d:?}", look.object_id);
            sent += usize::from(chosen.is_some());
            let (without, d) = decide(&never_apart, look, &robot, frame);
            assert!(without.is_none() || without.as_deref() == Some(look.object_id.as_str()), "{d:?}");
            sent_without += usize::from(without.is_some());
        }
    }
    // The rule is what sends them: without it two cards alike send nothing.
    assert!(sent > sent_without, "{sent} sent with the rule, {sent_without} without");
}

#[test]
fn two_cards_alike_on_twin_mugs_are_told_apart_by_the_texture_around_each_card() {
    // Two identical white mugs (o0, o2), a drink card on each, both seen by
    // the robot; their surrounds' colours lie within the card margin
    // (scenarios/regressions/two-cards-alike-on-twin-mugs.yml).
    let (robot, looks) = su_case("scenarios/regressions/two-cards-alike-on-twin-mugs.yml", 10);
    let without = MatcherConfig { card_texture_min: 0.0, ..MatcherConfig::default() };
    let (mut sent, mut by_texture, mut sent_without, mut looked) = (0, 0, 0, 0);
    for look in looks.iter().filter(|l| l.object_id == "o0" || l.object_id == "o2") {
        looked += 1;
        for frame in 0..robot.frames.len() {
            let (chosen, d) = decide(&MatcherConfig::default(), look, &robot, frame);
            assert!(chosen.is_none() || chosen.as_deref() == Some(look.object_id.as_str()), "a look at {} sent to {chosen:?}: {d:?}", look.object_id);
            sent += usize::from(chosen.is_some());
            by_texture += usize::from(d.surround_texture.is_some());
            let (old, d) = decide(&without, look, &robot, frame);
            assert!(old.is_none() || old.as_deref() == Some(look.object_id.as_str()), "{d:?}");
            sent_without += usize::from(old.is_some());
        }
    }
    assert!(looked >= 4, "{looked} looks at the mugs");
    // The rule is what sends them: without it two cards alike send (nearly) nothing.
    assert!(by_texture > 0 && sent > sent_without, "{sent} sent with the rule ({by_texture} by the texture), {sent_without} without");
}
