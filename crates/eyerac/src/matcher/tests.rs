//! The matcher on real photographs (Debian's opencv-doc), not on images the
//! project made.

use opencv::core::Mat;
use opencv::prelude::*;

use super::features::{Detector, MatcherKind, detect, ratio_matches};
use super::*;
use crate::schema::MatchResult;

const DATA: &str = crate::cvmat::OPENCV_DATA;

fn read_gray(name: &str) -> Mat {
    let m = opencv::imgcodecs::imread(format!("{DATA}/{name}"), opencv::imgcodecs::IMREAD_GRAYSCALE).unwrap();
    assert!(!m.empty(), "{name}: install opencv-doc (scripts/setup)");
    m
}

fn bbox(label: &str, x: f32, y: f32, w: f32, h: f32) -> BoundingBox {
    BoundingBox { x, y, width: w, height: h, confidence: 0.9, label: label.into() }
}

/// box_in_scene.png's objects, boxed by eye: the Bastoncini box (the one
/// box.png shows), the Basmati box, the book and the bag.
fn scene_boxes(labels: [&str; 4]) -> Detections {
    let boxes = vec![bbox(labels[0], 95.0, 160.0, 175.0, 145.0), bbox(labels[1], 235.0, 155.0, 150.0, 190.0), bbox(labels[2], 145.0, 5.0, 255.0, 185.0), bbox(labels[3], 60.0, 260.0, 240.0, 124.0)];
    Detections { class_ids: vec![0; 4], boxes, image_width: 512, image_height: 384, ..Detections::default() }
}

#[test]
fn comparative_finds_the_box_among_real_neighbours() {
    let cfg = MatcherConfig::default();
    let cutout = cutout_features(&cfg, &read_gray("box.png"), None).unwrap();
    let robot = read_gray("box_in_scene.png");
    let d = find_object(&cfg, &cutout, &["box".into()], &robot, &scene_boxes(["box"; 4]), None).unwrap();
    assert_eq!(d.object, Ok(0), "{d:?}");
    assert_eq!(d.method, Some(MatchMethod::Comparative));
    assert!(d.inliers >= 15, "{d:?}");
    // The primary taken, the next best of the same class is not good enough.
    let d2 = find_object(&cfg, &cutout, &["box".into()], &robot, &scene_boxes(["box"; 4]), Some(0)).unwrap();
    assert!(d2.object.is_err() || d2.object != Ok(0), "never the primary box again: {d2:?}");
}

#[test]
fn matches_that_place_the_card_on_another_box_than_theirs_are_no_send() {
    // The cutout shows the card's neighbours too; matches on a neighbour
    // place the card off it. Here the box's matches place the cutout's
    // "card" (the middle of box.png) inside a second, tight box listed
    // first, which owns it (ties go to the earlier box): refused, where
    // before the box with the matches was sent.
    let cfg = MatcherConfig { surround_max_distance: 0.0, ..MatcherConfig::default() };
    let card = bbox("pick", 120.0, 80.0, 60.0, 60.0);
    let cutout = cutout_features(&cfg, &read_gray("box.png"), Some(&card)).unwrap();
    let robot = read_gray("box_in_scene.png");
    let alone = scene_boxes(["box"; 4]);
    let d = find_object(&cfg, &cutout, &["box".into()], &robot, &alone, None).unwrap();
    assert_eq!(d.object, Ok(0), "{d:?}");
    let placed = d.card.expect("the homography places the card");
    let (x0, y0, x1, y1) = card::bounds(&placed.map(|p| (p[0], p[1])));
    let mut dets = alone.clone();
    dets.boxes.insert(0, bbox("box", x0, y0, x1 - x0, y1 - y0));
    dets.class_ids.insert(0, 0);
    let d = find_object(&cfg, &cutout, &["box".into()], &robot, &dets, None).unwrap();
    let why = d.object.unwrap_err();
    assert!(why.contains("place the card on box 0"), "{why}");
}

#[test]
fn class_gate_then_in_the_wild_with_its_own_gate() {
    let robot = read_gray("box_in_scene.png");
    let dets = scene_boxes(["box", "box", "book", "bag"]);
    // No allowed class present and no fallback: nothing.
    let strict = MatcherConfig { in_the_wild: false, ..MatcherConfig::default() };
    let cutout = cutout_features(&strict, &read_gray("box.png"), None).unwrap();
    let d = find_object(&strict, &cutout, &["cup".into()], &robot, &dets, None).unwrap();
    assert!(d.object.unwrap_err().contains("no robot box of class"));
    // With the fallback: the Bastoncini box, found in the whole image and gated.
    let cfg = MatcherConfig::default();
    let d = find_object(&cfg, &cutout, &["cup".into()], &robot, &dets, None).unwrap();
    assert_eq!((d.object.clone(), d.method), (Ok(0), Some(MatchMethod::InTheWild)), "{d:?}");
    assert!(d.inliers as usize >= cfg.min_inliers);
}

#[test]
fn a_different_scene_is_rejected_not_guessed() {
    // The box is nowhere in the graffiti: every mode must say no.
    let cfg = MatcherConfig::default();
    let cutout = cutout_features(&cfg, &read_gray("box.png"), None).unwrap();
    let robot = read_gray("graf3.png");
    let dets = Detections {
        boxes: vec![bbox("box", 100.0, 100.0, 200.0, 200.0), bbox("box", 400.0, 300.0, 250.0, 200.0), bbox("book", 0.0, 0.0, 800.0, 640.0)],
        class_ids: vec![0; 3],
        image_width: 800,
        image_height: 640,
        ..Detections::default()
    };
    let d = find_object(&cfg, &cutout, &["box".into()], &robot, &dets, None).unwrap();
    assert!(d.object.is_err(), "{d:?}");
    // Why 8 inliers without a card to check around: 6 accept a box here.
    let six = MatcherConfig { min_inliers: 6, ..cfg.clone() };
    assert!(find_object(&six, &cutout, &["box".into()], &robot, &dets, None).unwrap().object.is_ok());
    // The paper's rule alone (≥ 5 ratio-test matches, no geometry) is what
    // sent wrong tasks: show the difference on the same input.
    let paper = MatcherConfig { verification: Verification::None, in_the_wild: false, ..MatcherConfig::default() };
    let p = find_object(&paper, &cutout, &["box".into()], &robot, &dets, None).unwrap();
    assert!(p.object.is_ok(), "the paper's rule sends here (measured: 25 chance matches): {p:?}");
}

#[test]
fn graffiti_inliers_agree_with_the_ground_truth_homography() {
    let (a, b) = (read_gray("graf1.png"), read_gray("graf3.png"));
    let fa = detect(Detector::Akaze, &a).unwrap();
    let fb = detect(Detector::Akaze, &b).unwrap();
    let good = ratio_matches(MatcherKind::Flann, Detector::Akaze, &fa, &fb, 0.75).unwrap();
    assert!(good.len() > 50, "{} matches", good.len());
    // H1to3p maps graf1 to graf3.
    let h = [[7.6285898e-01, -2.9922929e-01, 2.2567123e+02], [3.3443473e-01, 1.0143901e+00, -7.6999973e+01], [3.4663091e-04, -1.4364524e-05, 1.0]];
    let project = |p: (f32, f32)| {
        let (x, y) = (p.0 as f64, p.1 as f64);
        let w = h[2][0] * x + h[2][1] * y + h[2][2];
        ((h[0][0] * x + h[0][1] * y + h[0][2]) / w, (h[1][0] * x + h[1][1] * y + h[1][2]) / w)
    };
    let (src, dst) = pairs(&fa, &fb, &good, 0.0, 0.0).unwrap();
    let (est, inlier) = homography(&src, &dst, 3.0).unwrap().expect("a homography");
    let n_in = inlier.iter().filter(|&&b| b).count();
    assert!(n_in > 100, "{n_in} inliers");
    // The inliers are correct matches by the ground truth: within 3 px of
    // it (RANSAC's 3 px are measured against its own estimate, so a few
    // lie just beyond), none far off.
    let err: Vec<f64> = (0..src.len())
        .filter(|&i| inlier[i])
        .map(|i| {
            let p = project(src[i]);
            (p.0 - dst[i].0 as f64).hypot(p.1 - dst[i].1 as f64)
        })
        .collect();
    let beyond = err.iter().filter(|&&e| e >= 3.0).count();
    let worst = err.iter().cloned().fold(0.0, f64::max);
    assert!(beyond as f64 <= 0.05 * n_in as f64 && worst < 4.5, "{beyond} of {n_in} inliers beyond 3 px of the ground truth, worst {worst:.2} px");
    // And the estimated homography is the ground truth's within 3 px over graf1.
    for (x, y) in [(0.0, 0.0), (799.0, 0.0), (799.0, 639.0), (0.0, 639.0), (400.0, 320.0)] {
        let w = est[6] * x + est[7] * y + est[8];
        let e = ((est[0] * x + est[1] * y + est[2]) / w, (est[3] * x + est[4] * y + est[5]) / w);
        let g = project((x as f32, y as f32));
        assert!((e.0 - g.0).hypot(e.1 - g.1) < 3.0, "at ({x}, {y}): {e:?} vs {g:?}");
    }
}

#[test]
fn empty_tiny_and_featureless_inputs_are_explicit_rejections() {
    let cfg = MatcherConfig::default();
    let robot = read_gray("box_in_scene.png");
    let cutout = cutout_features(&cfg, &read_gray("box.png"), None).unwrap();
    // No boxes.
    let none = Detections { image_width: 512, image_height: 384, ..Detections::default() };
    assert!(find_object(&cfg, &cutout, &["box".into()], &robot, &none, None).unwrap().object.unwrap_err().contains("no objects"));
    // Only a 5 px box, and one outside the image.
    let tiny = Detections { boxes: vec![bbox("box", 10.0, 10.0, 5.0, 5.0), bbox("box", 900.0, 900.0, 50.0, 50.0)], class_ids: vec![0, 0], ..none.clone() };
    let strict = MatcherConfig { in_the_wild: false, ..cfg.clone() };
    assert!(find_object(&strict, &cutout, &["box".into()], &robot, &tiny, None).unwrap().object.unwrap_err().contains("too small"));
    // A featureless cutout: zero keypoints.
    let flat = Mat::new_rows_cols_with_default(100, 100, opencv::core::CV_8UC1, 128.0.into()).unwrap();
    let empty = cutout_features(&cfg, &flat, None).unwrap();
    assert_eq!(empty.len(), 0);
    let d = find_object(&cfg, &empty, &["box".into()], &robot, &scene_boxes(["box"; 4]), None).unwrap();
    assert!(d.object.unwrap_err().contains("keypoints"));
    // An empty image has no features either (no panic).
    assert_eq!(detect(Detector::Akaze, &Mat::default()).unwrap().len(), 0);
}

#[test]
fn same_input_same_decision() {
    let cfg = MatcherConfig::default();
    let robot = read_gray("box_in_scene.png");
    let dets = scene_boxes(["box", "box", "book", "bag"]);
    let run = || {
        let cutout = cutout_features(&cfg, &read_gray("box.png"), None).unwrap();
        find_object(&cfg, &cutout, &["cup".into()], &robot, &dets, None).unwrap()
    };
    let first = run();
    for _ in 0..3 {
        assert_eq!(run(), first);
    }
}

#[test]
fn masking_the_pictogram_drops_only_its_keypoints() {
    let cfg = MatcherConfig { mask_pictogram: true, ..MatcherConfig::default() };
    let img = read_gray("box_in_scene.png");
    let all = cutout_features(&MatcherConfig { mask_pictogram: false, ..cfg.clone() }, &img, None).unwrap();
    let card = bbox("drink", 100.0, 100.0, 100.0, 100.0);
    let masked = cutout_features(&cfg, &img, Some(&card)).unwrap();
    assert!(masked.len() < all.len() && masked.len() > all.len() / 2);
    for i in 0..masked.len() {
        let (x, y) = masked.features.point(i).unwrap();
        assert!(!((85.0..215.0).contains(&x) && (85.0..215.0).contains(&y)), "({x}, {y}) is on the card");
    }
    assert_eq!(masked.features.descriptors.rows() as usize, masked.len());
}

#[test]
fn fundamental_verification_needs_eight_pairs_and_finds_the_graffiti_inliers() {
    let (a, b) = (read_gray("graf1.png"), read_gray("graf3.png"));
    let fa = detect(Detector::Akaze, &a).unwrap();
    let fb = detect(Detector::Akaze, &b).unwrap();
    let good = ratio_matches(MatcherKind::Flann, Detector::Akaze, &fa, &fb, 0.75).unwrap();
    let (src, dst) = pairs(&fa, &fb, &good, 0.0, 0.0).unwrap();
    assert_eq!(fundamental_inliers(&src[..7], &dst[..7], 3.0).unwrap(), None);
    let mask = fundamental_inliers(&src, &dst, 3.0).unwrap().unwrap();
    let n = mask.iter().filter(|&&m| m).count();
    // A plane satisfies the epipolar constraint too: at least the homography's inliers.
    assert!(n >= homography_inliers(&src, &dst, 3.0).unwrap(), "{n}");
}

fn image_of(name: &str, frame_index: u64, host: f64) -> Image {
    let m = opencv::imgcodecs::imread(format!("{DATA}/{name}"), opencv::imgcodecs::IMREAD_COLOR).unwrap();
    Image {
        width: m.cols() as u32,
        height: m.rows() as u32,
        encoding: "bgr8".into(),
        data: arrow_buffer::Buffer::from_vec(m.data_bytes().unwrap().to_vec()),
        frame: crate::schema::FrameRef { camera_id: "robot".into(), frame_index, timestamp: host, host_timestamp: host },
    }
}

#[test]
fn the_service_pairs_image_and_detections_of_one_frame_and_matches_both_objects() {
    use crate::schema::{ObjectRole, Selection};
    use service::MatcherService;
    // box.png has no card around which to check colours: pairing only.
    let cfg = MatcherConfig { surround_max_distance: 0.0, ..MatcherConfig::default() };
    let mut svc = MatcherService::new(cfg.clone());
    let now = 100.0;
    let cutout = image_of("box.png", 0, now);
    let sel = Selection {
        selection_id: 7,
        task: "fill-cup".into(),
        allowed_classes: vec!["box".into()],
        // A card far off the box's texture, so masking leaves the box alone.
        pictogram: bbox("fill-cup", 0.0, 0.0, 4.0, 4.0),
        cutout: cutout.clone(),
        secondary_classes: vec!["box".into()],
        secondary_cutout: Some(cutout),
        ..Selection::default()
    };
    // Only the image of frame 5 and detections of frame 4 so far: no pair, the selection waits.
    let mut dets = scene_boxes(["box"; 4]);
    dets.frame = crate::schema::FrameRef { camera_id: "robot".into(), frame_index: 4, timestamp: now, host_timestamp: now };
    assert!(svc.on_robot_image(image_of("box_in_scene.png", 5, now), now).is_empty());
    assert!(svc.on_robot_detections(dets.clone(), now).is_empty());
    assert!(svc.on_selection(sel.clone(), now).is_empty(), "frame 4 has no image, frame 5 no detections");
    dets.frame.frame_index = 5;
    let out = svc.on_robot_detections(dets, now + 0.05);
    assert_eq!(out.len(), 2, "{out:?}");
    assert_eq!((out[0].role, out[0].object.as_ref().map(|o| o.0.x)), (ObjectRole::Primary, Ok(95.0)));
    assert_eq!(out[0].robot_frame.frame_index, 5);
    // The secondary never takes the primary's box; the same box image has no second copy here.
    assert_eq!(out[1].role, ObjectRole::Secondary);
    assert!(out[1].object.as_ref().map(|o| o.0.x != 95.0).unwrap_or(true), "{:?}", out[1]);
    // No robot frame at all: an explicit rejection after the wait, not silence.
    let mut lonely = MatcherService::new(cfg);
    assert!(lonely.on_selection(sel, now).is_empty());
    let late = lonely.tick(now + 2.0);
    assert_eq!(late.len(), 2);
    assert!(late.iter().all(|r| r.object.as_ref().unwrap_err().contains("no fresh robot frame")));
}

#[test]
fn the_matcher_component_answers_with_its_producer_and_counts_what_it_set_aside() {
    use crate::component::Component;
    use crate::schema::{Message, Selection};
    use service::MatcherService;
    let mut svc = MatcherService::new(MatcherConfig { surround_max_distance: 0.0, ..MatcherConfig::default() });
    svc.producer = "eyerac-matcher 0.1.0 test".into();
    let now = 100.0;
    let sel = Selection {
        selection_id: 9,
        task: "fill-cup".into(),
        allowed_classes: vec!["box".into()],
        pictogram: bbox("fill-cup", 0.0, 0.0, 4.0, 4.0),
        cutout: image_of("box.png", 0, now),
        ..Selection::default()
    };
    let mut dets = scene_boxes(["box"; 4]);
    dets.frame = crate::schema::FrameRef { camera_id: "robot".into(), frame_index: 5, timestamp: now, host_timestamp: now };
    assert!(svc.on_input("color", image_of("box_in_scene.png", 5, now).to_arrow().as_ref(), now).unwrap().sent.is_empty());
    assert!(svc.on_input("detections", dets.to_arrow().as_ref(), now).unwrap().sent.is_empty());
    let r = svc.on_input("selection", sel.to_arrow().as_ref(), now).unwrap();
    assert_eq!(r.sent.len(), 1, "{:?}", r.log);
    let m = MatchResult::from_arrow(r.sent[0].1.as_ref()).unwrap();
    assert_eq!((r.sent[0].0, m.selection_id, m.producer.as_str()), ("match_result", 9, "eyerac-matcher 0.1.0 test"));
    assert!(r.log[0].starts_with("selection 9 fill-cup primary: box box at"), "{:?}", r.log);
    // A cutout sent ahead that cannot be described is set aside, counted.
    let mut broken = image_of("box.png", 1, now);
    broken.width += 1;
    let r = svc.on_input("cutout_ahead", broken.to_arrow().as_ref(), now).unwrap();
    assert_eq!(r.dropped.iter().map(|d| d.kind).collect::<Vec<_>>(), ["cutout-not-described"]);
    // A message of another type, and an input it does not declare.
    assert!(svc.on_input("selection", dets.to_arrow().as_ref(), now).unwrap_err().why.starts_with("selection: "));
    assert_eq!(svc.on_input("gaze", dets.to_arrow().as_ref(), now).unwrap_err().kind, "bad-input");
    // At the end: how many selections found their cutout described ahead.
    assert_eq!(svc.finish().unwrap().events, [("cutout-described-ahead".to_string(), 0), ("cutout-described-late".to_string(), 1)]);
}

#[test]
fn detections_that_come_a_dozen_frames_after_their_image_still_find_it() {
    use crate::schema::Selection;
    use service::MatcherService;
    let cfg = MatcherConfig { surround_max_distance: 0.0, ..MatcherConfig::default() };
    let mut svc = MatcherService::new(cfg);
    let (t0, period) = (100.0, 1.0 / 30.0);
    let cutout = image_of("box.png", 0, t0);
    let sel = Selection { selection_id: 8, task: "fill-cup".into(), allowed_classes: vec!["box".into()], pictogram: bbox("fill-cup", 0.0, 0.0, 4.0, 4.0), cutout, ..Selection::default() };
    // 30 fps images; the detector, behind on a loaded host, answers frame 3
    // when frame 15 is in: 400 ms later, still fresh.
    for i in 0..16u64 {
        assert!(svc.on_robot_image(image_of("box_in_scene.png", i, t0 + i as f64 * period), t0 + i as f64 * period).is_empty());
    }
    let now = t0 + 15.0 * period;
    assert!(svc.on_selection(sel, now).is_empty());
    let mut dets = scene_boxes(["box"; 4]);
    dets.frame = crate::schema::FrameRef { camera_id: "robot".into(), frame_index: 3, timestamp: t0 + 3.0 * period, host_timestamp: t0 + 3.0 * period };
    let out = svc.on_robot_detections(dets, now + 0.01);
    assert_eq!(out.len(), 1, "{out:?}");
    assert_eq!((out[0].robot_frame.frame_index, out[0].object.as_ref().map(|o| o.0.x)), (3, Ok(95.0)));
}

fn vote(x: f32, class: u32) -> Vec<MatchResult> {
    vec![MatchResult { object: Ok((bbox("cup", x, 10.0, 40.0, 40.0), class)), ..MatchResult::default() }]
}

fn miss(why: &str) -> Vec<MatchResult> {
    vec![MatchResult { object: Err(why.into()), ..MatchResult::default() }]
}

#[test]
fn k_of_n_confirms_only_agreeing_frames() {
    use confirm::{Confirmation, verdict};
    let c = Confirmation { k: 2, n: 3, min_iou: 0.5 };
    assert!(c.validate().is_ok());
    // Not a majority, or k > n: refused (two objects could both be confirmed).
    assert!(Confirmation { k: 1, n: 3, ..c }.validate().is_err());
    assert!(Confirmation { k: 2, n: 4, ..c }.validate().is_err());
    assert!(Confirmation { k: 4, n: 3, ..c }.validate().is_err());
    // One frame: undecided; two agreeing (a 2 px shift): confirmed, newest frame's box.
    assert_eq!(verdict(c, &[vote(10.0, 1)]), None);
    let v = verdict(c, &[vote(10.0, 1), vote(12.0, 1)]).unwrap();
    assert_eq!(v[0].object.as_ref().unwrap().0.x, 12.0);
    // Two different boxes, then a miss: cannot reach 2 → rejected with the count.
    let r = verdict(c, &[vote(10.0, 1), vote(100.0, 1), miss("too few")]).unwrap();
    assert!(r[0].object.as_ref().unwrap_err().starts_with("confirmed on 1 of 3"), "{r:?}");
    // Same place, other class: not the same object.
    assert_eq!(verdict(c, &[vote(10.0, 1), vote(10.0, 2)]), None);
    // Two misses: rejected early, without a third frame.
    assert!(verdict(c, &[miss("a"), miss("b")]).unwrap()[0].object.is_err());
    // The first frame decides with confirmation off.
    assert_eq!(verdict(Confirmation::SINGLE, &[miss("a")]).unwrap(), miss("a"));
    // A secondary must agree too; the primary stands alone when it does not.
    let pair = |x: f32, y: f32| vec![vote(x, 1).remove(0), MatchResult { role: crate::schema::ObjectRole::Secondary, ..vote(y, 3).remove(0) }];
    assert_eq!(verdict(c, &[pair(10.0, 200.0), pair(10.0, 300.0)]), None);
    let r = verdict(c, &[pair(10.0, 200.0), pair(10.0, 300.0), pair(10.0, 400.0)]).unwrap();
    assert!(r[0].object.is_ok() && r[1].object.as_ref().unwrap_err().contains("secondary confirmed on 1 of 3"), "{r:?}");
    let r = verdict(c, &[pair(10.0, 200.0), pair(10.0, 300.0), pair(10.0, 300.0)]).unwrap();
    assert_eq!(r[1].object.as_ref().unwrap().0.x, 300.0);
}

#[test]
fn the_service_confirms_a_selection_over_successive_frames() {
    use crate::schema::Selection;
    use service::MatcherService;
    let cfg = MatcherConfig { surround_max_distance: 0.0, ..MatcherConfig::default() };
    let mut svc = MatcherService::new(cfg);
    svc.confirmation = confirm::Confirmation { k: 2, n: 3, min_iou: 0.5 };
    let now = 100.0;
    // A "card" on the box's face: the matches must place it on the box chosen.
    let pictogram = BoundingBox { x: 120.0, y: 80.0, width: 60.0, height: 60.0, confidence: 0.9, label: "pick".into() };
    let sel = Selection { selection_id: 9, task: "pick".into(), allowed_classes: vec!["box".into()], cutout: image_of("box.png", 0, now), pictogram, ..Selection::default() };
    let frame = |svc: &mut MatcherService, i: u64, t: f64| {
        let mut dets = scene_boxes(["box"; 4]);
        dets.frame = crate::schema::FrameRef { camera_id: "robot".into(), frame_index: i, timestamp: t, host_timestamp: t };
        let mut out = svc.on_robot_image(image_of("box_in_scene.png", i, t), t);
        out.extend(svc.on_robot_detections(dets, t));
        out
    };
    assert!(frame(&mut svc, 1, now).is_empty());
    // Decided on frame 1, waits for a second frame.
    assert!(svc.on_selection(sel.clone(), now).is_empty());
    let out = frame(&mut svc, 2, now + 0.07);
    assert_eq!(out.len(), 1, "{out:?}");
    assert_eq!((out[0].object.as_ref().map(|o| o.0.x), out[0].robot_frame.frame_index), (Ok(95.0), 2));
    // Frames stop coming: after the wait, a rejection naming the count.
    assert!(svc.on_selection(sel, now + 0.1).is_empty());
    let late = svc.tick(now + 1.2);
    assert_eq!(late.len(), 1);
    assert!(late[0].object.as_ref().unwrap_err().starts_with("confirmed on 1 of 1"), "{late:?}");
}

#[test]
fn the_service_takes_its_settings_and_names_a_bad_one() {
    use service::MatcherService;
    let get = |pairs: &'static [(&'static str, &'static str)]| move |k: &str| pairs.iter().find(|p| p.0 == k).map(|p| p.1.to_string());
    let s = MatcherService::from_settings(get(&[("MATCH_MIN_INLIERS", "9"), ("MATCH_RATIO", "0.7"), ("MATCH_CONFIRM_K", "2"), ("MATCH_CONFIRM_N", "3")])).unwrap();
    assert_eq!((s.cfg.min_inliers, s.cfg.ratio, s.confirmation.k, s.confirmation.n), (9, 0.7, 2, 3));
    // Unset: the library's defaults, the same as MatcherService::new.
    let d = MatcherService::from_settings(get(&[])).unwrap();
    assert_eq!(d.cfg, MatcherConfig::default());
    let e = MatcherService::from_settings(get(&[("MATCH_MIN_INLIERS", "many")])).err().unwrap();
    assert_eq!((e.key.as_str(), e.value.as_str()), ("MATCH_MIN_INLIERS", "many"), "{e}");
    let e = MatcherService::from_settings(get(&[("MATCH_CONFIRM_K", "4"), ("MATCH_CONFIRM_N", "3")])).err().unwrap();
    assert!(e.key.starts_with("MATCH_CONFIRM_K") && e.value.contains("k 4 n 3"), "{e}");
}

/// A bgr8 image of `w`×`h` in one colour, with white squares at `cards`.
fn painted(w: i32, h: i32, bgr: (f64, f64, f64), rects: &[((i32, i32, i32, i32), (f64, f64, f64))]) -> Mat {
    use opencv::core::{Rect, Scalar};
    let mut m = Mat::new_rows_cols_with_default(h, w, opencv::core::CV_8UC3, Scalar::new(bgr.0, bgr.1, bgr.2, 0.0)).unwrap();
    for ((x, y, rw, rh), c) in rects {
        opencv::imgproc::rectangle(&mut m, Rect::new(*x, *y, *rw, *rh), Scalar::new(c.0, c.1, c.2, 0.0), -1, opencv::imgproc::LINE_8, 0).unwrap();
    }
    m
}

#[test]
fn a_twin_is_told_apart_by_its_look_only_when_it_looks_unlike_the_users_object() {
    let (red, blue, white) = ((30.0, 30.0, 200.0), (200.0, 60.0, 20.0), (255.0, 255.0, 255.0));
    // The user's view: a red object around its card.
    let cutout = Cutout { features: Features::empty(), card: Some(bbox("card", 70.0, 70.0, 60.0, 60.0)), colour: Some(painted(200, 200, red, &[((70, 70, 60, 60), white)])), card_quad: None };
    let card: card::Quad = [(40.0, 40.0), (100.0, 40.0), (100.0, 100.0), (40.0, 100.0)];
    let dets = |boxes: Vec<BoundingBox>| Detections { class_ids: vec![0; boxes.len()], boxes, ..Default::default() };
    let two = dets(vec![bbox("cup", 10.0, 10.0, 120.0, 120.0), bbox("cup", 210.0, 10.0, 120.0, 120.0)]);
    let cfg = MatcherConfig::default();
    // The robot's view: the chosen red box with the card, and a twin of
    // the same class in another colour, or in the same.
    let unlike = painted(340, 140, (128.0, 128.0, 128.0), &[((10, 10, 120, 120), red), ((40, 40, 60, 60), white), ((210, 10, 120, 120), blue)]);
    let alike = painted(340, 140, (128.0, 128.0, 128.0), &[((10, 10, 120, 120), red), ((40, 40, 60, 60), white), ((210, 10, 120, 120), red)]);
    let m_unlike = twin_margin(&cfg, &cutout, &unlike, &two, 0, &card, 1).unwrap().unwrap();
    let m_alike = twin_margin(&cfg, &cutout, &alike, &two, 0, &card, 1).unwrap().unwrap();
    assert!(m_unlike > 0.5, "a blue twin of a red object: {m_unlike}");
    assert!(m_alike.abs() < 0.1, "a red twin: {m_alike}");
    // Nothing to compare (no colour in the cutout, a box of no pixels): no margin, the twin refuses.
    let grey = Cutout { features: Features::empty(), card: cutout.card.clone(), colour: None, card_quad: None };
    assert_eq!(twin_margin(&cfg, &grey, &unlike, &two, 0, &card, 1).unwrap(), None);
    let tiny = dets(vec![bbox("cup", 10.0, 10.0, 120.0, 120.0), bbox("cup", 338.0, 10.0, 2.0, 2.0)]);
    assert_eq!(twin_margin(&cfg, &cutout, &unlike, &tiny, 0, &card, 1).unwrap(), None);
    // In the robot's own image: the blue twin is unlike the red object, the red one alike.
    let u_unlike = twin_unlikeness(&unlike, &two, 0, &card, 1).unwrap().unwrap();
    let u_alike = twin_unlikeness(&alike, &two, 0, &card, 1).unwrap().unwrap();
    assert!(u_unlike > 0.9, "a blue twin of a red object: {u_unlike}");
    assert!(u_alike < 0.1, "a red twin: {u_alike}");
    assert_eq!(twin_unlikeness(&unlike, &tiny, 0, &card, 1).unwrap(), None);
}

/// `img` warped by the homography `h` (row-major, source → destination).
fn warped(img: &Mat, h: &[f64; 9], w: i32, hh: i32) -> Mat {
    let m = Mat::from_slice_2d(&[&h[0..3], &h[3..6], &h[6..9]]).unwrap();
    let mut out = Mat::default();
    opencv::imgproc::warp_perspective(img, &mut out, &m, opencv::core::Size::new(w, hh), opencv::imgproc::INTER_AREA, opencv::core::BORDER_CONSTANT, opencv::core::Scalar::all(0.0)).unwrap();
    out
}

#[test]
fn the_surround_texture_names_the_card_on_the_object_the_user_saw() {
    // The user's view: a card stuck on a printed surface (a photograph).
    let photo = opencv::imgcodecs::imread(format!("{DATA}/graf1.png"), opencv::imgcodecs::IMREAD_COLOR).unwrap();
    assert!(!photo.empty(), "graf1.png: install opencv-doc (scripts/setup)");
    let user = Mat::roi(&photo, opencv::core::Rect::new(200, 150, 240, 240)).unwrap().try_clone().unwrap();
    let card_quad: card::Quad = [(90.0, 90.0), (150.0, 90.0), (150.0, 150.0), (90.0, 150.0)];
    let cutout = Cutout { features: Features::empty(), card: Some(bbox("card", 90.0, 90.0, 60.0, 60.0)), colour: Some(user.try_clone().unwrap()), card_quad: Some(card_quad) };
    // The robot sees the same surface from elsewhere: smaller, turned, slanted, darker.
    let h = [0.45, -0.12, 60.0, 0.10, 0.40, 40.0, 0.0004, 0.0002, 1.0];
    let mut robot_bgr = warped(&user, &h, 320, 240);
    let mut dim = Mat::default();
    robot_bgr.convert_to(&mut dim, -1, 0.6, 10.0).unwrap();
    robot_bgr = dim;
    let mut robot = Mat::default();
    opencv::imgproc::cvt_color_def(&robot_bgr, &mut robot, opencv::imgproc::COLOR_BGR2GRAY).unwrap();
    let same = surround_texture(&cutout, &robot, &h).unwrap().expect("a printed surround is measured");
    assert!(same.whole > 0.8 && same.fine > 0.6, "the same surround, seen from elsewhere in other light: {same:?}");
    // The same card placed elsewhere on the print: another object's surround.
    let elsewhere = [0.45, -0.12, 60.0 - 40.0, 0.10, 0.40, 40.0 - 30.0, 0.0004, 0.0002, 1.0];
    let shifted = warped(&user, &elsewhere, 320, 240);
    let mut other = Mat::default();
    opencv::imgproc::cvt_color_def(&shifted, &mut other, opencv::imgproc::COLOR_BGR2GRAY).unwrap();
    let moved = surround_texture(&cutout, &other, &h).unwrap().expect("measured");
    assert!(moved.whole < 0.45 && moved.fine < 0.3, "another place on the same print: {moved:?}");
    // A plain surface has no texture to tell by, and a card at the image's
    // edge too little surround: neither decides.
    let plain = Mat::new_rows_cols_with_default(240, 320, opencv::core::CV_8UC1, opencv::core::Scalar::all(128.0)).unwrap();
    assert_eq!(surround_texture(&cutout, &plain, &h).unwrap(), None);
    let off = [0.45, -0.12, 290.0, 0.10, 0.40, 40.0, 0.0004, 0.0002, 1.0];
    assert_eq!(surround_texture(&cutout, &robot, &off).unwrap(), None);
    // No card quad in the cutout (its frame not found): not measured.
    let unframed = Cutout { card_quad: None, ..cutout };
    assert_eq!(surround_texture(&unframed, &robot, &h).unwrap(), None);
}

#[test]
fn matches_on_a_card_the_robot_sees_are_not_the_objects_own() {
    // A card's frame in the robot's view matches corners and edges of any
    // print: with the card looked at hidden, matches from the cutout's
    // object onto the frame of a card alike beside it once "confirmed"
    // the object beside. Here the Bastoncini box's matches all lie off the
    // cutout's (absent) card: on the object. A card the robot sees over
    // the box's print takes the matches there off the object's count, not
    // off the inliers, where the rule is on.
    let cfg = MatcherConfig { robot_card_margin: 0.15, ..MatcherConfig::default() };
    let cutout = cutout_features(&cfg, &read_gray("box.png"), None).unwrap();
    let gray = read_gray("box_in_scene.png");
    let dets = scene_boxes(["box"; 4]);
    let open = RobotView::of(&gray).unwrap();
    *open.all_cards.borrow_mut() = Some(std::rc::Rc::new(Vec::new()));
    let seen = matches_on(&cfg, &cutout, &open, &dets, 0).unwrap().expect("the box is large enough");
    assert!(seen.on_object >= 15 && seen.on_object == seen.inliers, "{} of {}", seen.on_object, seen.inliers);
    let b = &dets.boxes[0];
    let over_the_box = [(b.x, b.y), (b.x + b.width, b.y), (b.x + b.width, b.y + b.height), (b.x, b.y + b.height)];
    let carded = RobotView::of(&gray).unwrap();
    *carded.all_cards.borrow_mut() = Some(std::rc::Rc::new(vec![over_the_box]));
    let on_card = matches_on(&cfg, &cutout, &carded, &dets, 0).unwrap().expect("the box is large enough");
    assert_eq!(on_card.inliers, seen.inliers);
    assert_eq!(on_card.on_object, 0);
    assert!(!passes(&cfg, &cutout, on_card.good, on_card.inliers, on_card.on_object));
}
