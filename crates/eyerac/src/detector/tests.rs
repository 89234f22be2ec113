use std::path::{Path, PathBuf};

use arrow_buffer::Buffer;
use proptest::prelude::*;

use super::*;

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures").join(name)
}

fn image(w: u32, h: u32) -> Image {
    Image { width: w, height: h, encoding: "bgr8".into(), data: Buffer::from_vec(vec![90u8; (w * h * 3) as usize]), ..Image::default() }
}

fn close(b: &BoundingBox, want: [f32; 4]) -> bool {
    [b.x, b.y, b.width, b.height].iter().zip(want).all(|(a, w)| (a - w).abs() < 1e-2)
}

#[test]
fn known_output_decodes_to_the_expected_boxes() {
    let mut d = Detector::load(DetectorConfig { model: fixture("yolo-known-output.onnx"), ..DetectorConfig::default() }).unwrap();
    assert_eq!(d.names, ["drink", "eat", "stop"]);
    assert_eq!((d.input_w, d.input_h), (64, 64));
    assert!(d.model_name.contains("yolo-known-output") && d.model_name.contains("fixture-1") && d.model_name.contains(" 3 classes #"), "{}", d.model_name);
    // A 3:2 image: scale 2/3, 10 px of padding above (Ultralytics' rounding).
    let got = d.detect(&image(96, 64)).unwrap();
    let summary: Vec<(String, f32)> = got.iter().map(|(b, _)| (b.label.clone(), b.confidence)).collect();
    assert_eq!(summary, [("drink".to_string(), 0.9), ("eat".to_string(), 0.7), ("drink".to_string(), 0.6)], "{got:?}");
    assert!(close(&got[0].0, [22.5, 22.5, 15.0, 15.0]), "{:?}", got[0]);
    assert!(close(&got[1].0, [24.0, 22.5, 15.0, 15.0]), "{:?}", got[1]);
    assert!(close(&got[2].0, [63.0, 18.0, 9.0, 9.0]), "{:?}", got[2]);
    assert_eq!(got.iter().map(|g| g.1).collect::<Vec<_>>(), [0, 1, 0]);
}

#[test]
fn an_export_with_the_80_coco_names_decodes_unchanged() {
    let mut d = Detector::load(DetectorConfig { model: fixture("yolo-coco80.onnx"), ..DetectorConfig::default() }).unwrap();
    assert_eq!(d.names.len(), 80);
    assert_eq!((d.names[0].as_str(), d.names[79].as_str()), ("person", "toothbrush"));
    let got = d.detect(&image(64, 64)).unwrap();
    assert_eq!(got.len(), 2);
    assert_eq!((got[0].0.label.as_str(), got[0].1), ("person", 0));
    assert!(close(&got[0].0, [22.0, 17.0, 20.0, 30.0]), "{:?}", got[0]);
    assert_eq!((got[1].0.label.as_str(), got[1].1), ("toothbrush", 79));
}

#[test]
fn missing_or_malformed_models_fail_at_load_with_the_file_named() {
    let e = Detector::load(DetectorConfig { model: "/nonexistent/pictograms.onnx".into(), ..DetectorConfig::default() }).err().unwrap();
    assert!(matches!(&e, DetectorError::ModelNotFound(p) if p.to_str() == Some("/nonexistent/pictograms.onnx")), "{e}");
    assert!(e.to_string().contains("/nonexistent/pictograms.onnx") && e.to_string().contains("not found"), "{e}");
    let bad = std::env::temp_dir().join(format!("eyerac-bad-{}.onnx", std::process::id()));
    std::fs::write(&bad, b"this is not a protobuf").unwrap();
    let e = Detector::load(DetectorConfig { model: bad.clone(), ..DetectorConfig::default() }).err().unwrap();
    assert!(matches!(&e, DetectorError::Model { model, .. } if *model == bad), "{e}");
    assert!(e.to_string().contains(bad.to_str().unwrap()), "{e}");
    std::fs::remove_file(bad).unwrap();
}

#[test]
fn unexpected_images_are_rejected_with_a_reason() {
    let mut d = Detector::load(DetectorConfig { model: fixture("yolo-known-output.onnx"), ..DetectorConfig::default() }).unwrap();
    let mono = Image { width: 4, height: 4, encoding: "mono8".into(), data: Buffer::from_vec(vec![0u8; 16]), ..Image::default() };
    assert!(matches!(d.detect(&mono), Err(DetectorError::Encoding(e)) if e == "mono8"));
    let mut truncated = image(8, 8);
    truncated.data = Buffer::from_vec(vec![0u8; 10]);
    assert!(matches!(d.detect(&truncated), Err(DetectorError::Image(e)) if e.to_string().contains("bytes")));
}

#[test]
fn nms_is_class_aware_and_ordered() {
    let c = |cx, class, score| Candidate { cx, cy: 10.0, w: 10.0, h: 10.0, score, class };
    let kept = nms(vec![c(10.0, 0, 0.6), c(11.0, 0, 0.9), c(11.0, 1, 0.5), c(40.0, 0, 0.4)], 0.45, 10);
    assert_eq!(kept, [c(11.0, 0, 0.9), c(11.0, 1, 0.5), c(40.0, 0, 0.4)]);
    assert_eq!(nms(vec![c(10.0, 0, 0.6), c(40.0, 0, 0.5)], 0.45, 1).len(), 1, "max detections");
    assert!(nms(Vec::new(), 0.45, 10).is_empty());
}

#[test]
fn decode_checks_shapes_and_skips_bad_values() {
    assert!(decode(&[0.0; 10], &[1, 5, 3], 0.5).is_err(), "length mismatch");
    assert!(decode(&[0.0; 12], &[1, 4, 3], 0.5).is_err(), "no class rows");
    assert!(decode(&[0.0; 12], &[6, 2], 0.5).is_err(), "rank");
    // A shape no buffer can hold is refused, not multiplied into an overflow.
    assert!(decode(&[0.0; 10], &[1, -5, 3], 0.5).is_err(), "negative");
    assert!(decode(&[0.0; 10], &[1, i64::MAX, 4], 0.5).is_err(), "overflow");
    // One candidate with NaN width, one fine.
    let out = [10.0, 20.0, f32::NAN, 5.0, 5.0, 5.0, 5.0, 5.0, 0.9, 0.9];
    let d = decode(&out, &[1, 5, 2], 0.5).unwrap();
    assert_eq!(d.len(), 1);
    assert_eq!(d[0].cx, 20.0);
}

#[test]
fn names_metadata_parses_like_python_reprs() {
    assert_eq!(parse_names("{0: 'drink', 1: \"fill-cup\"}").unwrap(), ["drink", "fill-cup"]);
    assert!(parse_names("{1: 'a'}").unwrap_err().to_string().contains("out of order"));
    assert!(parse_names("['a', 'b']").is_err());
    assert!(parse_names("{}").is_err());
}

proptest! {
    #[test]
    fn letterbox_round_trips_and_keeps_the_aspect(sw in 1u32..4000, sh in 1u32..3000, size in prop::sample::select(vec![320u32, 416, 640]), x in 0.0f32..1.0, y in 0.0f32..1.0) {
        let (lb, nw, nh) = Letterbox::fit(sw, sh, size, size);
        // One scale for both sides (aspect kept up to rounding), the longer side fills.
        prop_assert!(nw <= size && nh <= size && (nw == size || nh == size));
        prop_assert_eq!(nw, (sw as f32 * lb.scale).round() as u32);
        prop_assert_eq!(nh, (sh as f32 * lb.scale).round() as u32);
        let (px, py) = (x * sw as f32, y * sh as f32);
        let (ix, iy) = lb.to_input(px, py);
        prop_assert!(ix >= -0.5 && iy >= -0.5 && ix <= size as f32 + 0.5 && iy <= size as f32 + 0.5);
        let (bx, by) = lb.to_source(ix, iy);
        prop_assert!((bx - px).abs() < 1e-2 * sw.max(1) as f32 / 100.0 + 1e-2 && (by - py).abs() < 1e-2 * sh.max(1) as f32 / 100.0 + 1e-2);
    }
}

#[test]
fn a_region_of_interest_is_centred_on_the_gaze_and_moved_inside_the_frame() {
    assert_eq!(roi_window([640.0, 360.0], 256, 1280, 720), Some([512, 232, 256, 256]));
    // At the frame's corner the square slides in instead of being cut.
    assert_eq!(roi_window([5.0, 715.0], 256, 1280, 720), Some([0, 464, 256, 256]));
    assert_eq!(roi_window([-400.0, 9e9], 256, 1280, 720), Some([0, 464, 256, 256]));
    // A frame smaller than the square: the whole frame.
    assert_eq!(roi_window([10.0, 10.0], 256, 200, 100), Some([0, 0, 200, 100]));
    assert_eq!(roi_window([f64::NAN, 10.0], 256, 1280, 720), None);
    assert_eq!(roi_window([10.0, 10.0], 256, 0, 720), None);
}

#[test]
fn a_model_whose_classes_differ_from_the_catalog_is_refused_naming_both() {
    let d = Detector::load(DetectorConfig { model: fixture("yolo-known-output.onnx"), ..DetectorConfig::default() }).unwrap();
    let catalog = ["drink".to_string(), "stop".to_string(), "eat".to_string()];
    let e = check_names(&fixture("yolo-known-output.onnx"), &d.names, &catalog).unwrap_err().to_string();
    assert!(e.contains("yolo-known-output.onnx") && e.contains("[drink, eat, stop]") && e.contains("[drink, stop, eat]"), "{e}");
    check_names(&fixture("yolo-known-output.onnx"), &d.names, &d.names).unwrap();
}

#[test]
fn detections_in_a_region_come_back_in_the_whole_frames_pixels() {
    let mut d = Detector::load(DetectorConfig { model: fixture("yolo-known-output.onnx"), ..DetectorConfig::default() }).unwrap();
    let whole = image(96, 64);
    let in_crop = d.detect(&image(96, 64)).unwrap();
    // The same 96x64 content placed at (40, 30) of a larger frame.
    let big = image(200, 120);
    let got = d.detect_in(&big, Some([40, 30, 96, 64])).unwrap();
    assert_eq!(got.len(), in_crop.len());
    for ((g, _), (c, _)) in got.iter().zip(&in_crop) {
        assert!((g.x - (c.x + 40.0)).abs() < 1e-3 && (g.y - (c.y + 30.0)).abs() < 1e-3 && g.width == c.width, "{g:?} vs {c:?}");
    }
    assert_eq!(d.detect_in(&whole, None).unwrap(), in_crop);
    // A region outside the frame is an error, not a panic.
    assert!(matches!(d.detect_in(&big, Some([150, 30, 96, 64])), Err(DetectorError::RegionOutside { .. })));
    assert!(crop_image(&big, [u32::MAX, 0, 2, 2]).is_err());
}

#[test]
fn the_gaze_region_follows_the_latest_recent_gaze_and_ignores_nan() {
    let mut g = GazeRegion::new(192, 1.0);
    assert_eq!(g.region(1280, 720, 10.0), None, "no gaze yet: no region");
    assert!(g.on_gaze([0.5, 0.5], 10.0));
    assert_eq!(g.region(1280, 720, 10.5), Some([544, 264, 192, 192]));
    assert!(!g.on_gaze([f64::NAN, 0.5], 10.6));
    // An older point arriving late does not move the region back.
    g.on_gaze([0.0, 1.0], 9.0);
    assert_eq!(g.region(1280, 720, 10.9), Some([544, 264, 192, 192]));
    // Top-left corner (normalized origin is bottom-left): slid inside.
    g.on_gaze([0.0, 1.0], 11.0);
    assert_eq!(g.region(1280, 720, 11.1), Some([0, 0, 192, 192]));
    assert_eq!(g.region(1280, 720, 12.5), None, "stale gaze: no region");
}

#[test]
fn a_class_can_have_its_own_threshold_and_an_unknown_class_is_refused() {
    let cfg = |classes: &str| DetectorConfig { model: fixture("yolo-known-output.onnx"), class_confidence: parse_class_confidence(classes).unwrap(), ..DetectorConfig::default() };
    let labels = |d: &mut Detector| d.detect(&image(96, 64)).unwrap().into_iter().map(|(b, _)| (b.label, b.confidence)).collect::<Vec<_>>();
    // The fixture's stop scores 0.3: under the default 0.5, over its own 0.25.
    let mut d = Detector::load(cfg("stop=0.25")).unwrap();
    assert!(labels(&mut d).contains(&("stop".to_string(), 0.3)), "{:?}", labels(&mut d));
    // Drink held to 0.95: both drinks (0.9, 0.6) go, eat (0.7) stays.
    let mut d = Detector::load(cfg("drink=0.95")).unwrap();
    assert_eq!(labels(&mut d), [("eat".to_string(), 0.7)]);
    let e = Detector::load(cfg("brush=0.3")).err().unwrap().to_string();
    assert!(e.contains("brush") && e.contains("yolo-known-output"), "{e}");
    for bad in ["stop", "stop=2", "stop=0", "stop=x"] {
        assert!(parse_class_confidence(bad).is_err(), "{bad}");
    }
    assert_eq!(parse_class_confidence(" stop=0.4 , drink=0.9 ").unwrap(), [("stop".to_string(), 0.4), ("drink".to_string(), 0.9)]);
}

#[test]
fn on_demand_runs_every_frame_while_triggered_and_a_few_a_second_otherwise() {
    use super::OnDemand;
    assert_eq!(OnDemand::new(0.0, 0.25).err().map(|e| e.key), Some("YOLO_TRIGGER_HOLD_S".into()));
    assert_eq!(OnDemand::new(1.5, f64::NAN).err().map(|e| e.key), Some("YOLO_IDLE_PERIOD_S".into()));
    let mut d = OnDemand::new(1.5, 0.25).unwrap();
    // 30 fps with no trigger: the first frame, then one every 0.25 s.
    let frames = |d: &mut OnDemand, from: f64, to: f64| (0..).map(|i| from + i as f64 / 30.0).take_while(|t| *t < to).filter(|t| d.wants(*t)).count();
    assert_eq!(frames(&mut d, 0.0, 1.0), 4);
    // A dwell: every frame for the hold, then back to the idle rate.
    assert!(d.trigger(1.0));
    assert_eq!(frames(&mut d, 1.0, 2.5), 45);
    assert!(frames(&mut d, 2.5, 3.5) <= 5);
    // A second trigger within the hold extends it; a NaN one is ignored.
    assert!(d.trigger(4.0) && d.trigger(5.0) && !d.trigger(f64::NAN));
    assert_eq!(frames(&mut d, 4.0, 6.5), 75);
    // A clock that jumps back still runs frames (never silent for good).
    let mut d = OnDemand::new(1.5, 0.25).unwrap();
    assert!(d.wants(10.0) && d.wants(5.0) && !d.wants(5.1));
}

#[test]
fn a_frame_that_waited_behind_the_last_run_is_passed_over_but_never_more_than_two_in_a_row() {
    use super::FreshFrames;
    for bad in [0.0, -0.1, f64::NAN, f64::INFINITY] {
        assert_eq!(FreshFrames::new(bad).err().map(|e| e.key), Some("YOLO_MAX_FRAME_WAIT_S".into()), "{bad}");
    }
    let mut f = FreshFrames::new(0.1).unwrap();
    // Frames that come 80 ms after they were taken (Capture's own way, or
    // another machine's clock): each one runs.
    let frame = |i: u32| i as f64 / 30.0;
    assert!((0..10).all(|i| f.wants(frame(i), frame(i) + 0.08)));
    // After a 0.3 s run: the frame that waited is passed over, the newest runs.
    assert!(!f.wants(frame(10), frame(10) + 0.38) && f.wants(frame(19), frame(19) + 0.09));
    // Two in a row at most: a third late frame runs.
    assert!(!f.wants(frame(20), frame(20) + 0.5) && !f.wants(frame(21), frame(21) + 0.5) && f.wants(frame(22), frame(22) + 0.5));
    // A camera whose frames all come late from now on: one in three runs
    // while the quick frames are among the last 30 (8 of 26 frames), then every
    // one (34): its way is now the least.
    let runs = (23..83).filter(|i| f.wants(frame(*i), frame(*i) + 0.5)).count();
    assert_eq!(runs, 8 + 34);
    assert!((83..113).all(|i| f.wants(frame(i), frame(i) + 0.5)));
    // A time that cannot be compared runs (the schema refuses it upstream).
    assert!(f.wants(f64::NAN, 1.0));
    // In the component: the frame that waited counted, not answered; the next answered.
    use crate::component::Component;
    use crate::schema::Message;
    let model = fixture("yolo-known-output.onnx").to_string_lossy().into_owned();
    let settings = move |k: &str| match k {
        "YOLO_MODEL" => Some(model.clone()),
        "YOLO_MAX_FRAME_WAIT_S" => Some("0.1".into()),
        _ => None,
    };
    let (mut c, line) = component::DetectorComponent::from_settings(settings);
    assert!(c.is_loaded() && line.contains("max_wait_s: 0.1"), "{line}");
    let taken_at = |t: f64| {
        let mut i = image(96, 64);
        i.frame.host_timestamp = t;
        i.to_arrow()
    };
    assert_eq!(c.on_input("image", taken_at(0.99).as_ref(), 1.0).unwrap().sent.len(), 1);
    let r = c.on_input("image", taken_at(1.0).as_ref(), 1.4).unwrap();
    assert!(r.sent.is_empty() && r.events.iter().any(|e| e.0 == "frame-stale"), "{:?}", r.events);
    assert_eq!(c.on_input("image", taken_at(1.39).as_ref(), 1.4).unwrap().sent.len(), 1);
}

#[test]
fn the_detector_component_answers_each_image_and_without_a_model_counts_every_frame() {
    use crate::component::Component;
    use crate::schema::{Detections, Message};
    let model = fixture("yolo-known-output.onnx").to_string_lossy().into_owned();
    let (mut c, line) = component::DetectorComponent::from_settings(|k: &str| (k == "YOLO_MODEL").then(|| model.clone()));
    assert!(c.is_loaded() && line.contains("3 classes"), "{line}");
    let r = c.on_input("image", image(96, 64).to_arrow().as_ref(), 1.0).unwrap();
    assert_eq!(r.sent.len(), 1);
    let d = Detections::from_arrow(r.sent[0].1.as_ref()).unwrap();
    assert_eq!((r.sent[0].0, d.boxes.len(), d.image_width), ("detections", 3, 96));
    // An image it cannot read is a drop with its reason, never a reply.
    let mut truncated = image(8, 8);
    truncated.data = Buffer::from_vec(vec![0u8; 10]);
    assert_eq!(c.on_input("image", truncated.to_arrow().as_ref(), 1.1).unwrap_err().kind, "rejected-image");
    assert_eq!(c.on_input("image", d.to_arrow().as_ref(), 1.2).unwrap_err().kind, "bad-input");
    // Wired, unused by these settings: no answer, no drop.
    assert!(c.on_input("trigger", image(4, 4).to_arrow().as_ref(), 1.3).unwrap().sent.is_empty());
    assert_eq!(c.on_input("world", image(4, 4).to_arrow().as_ref(), 1.4).unwrap_err().kind, "bad-input");
    // No model: it stays, says why, and each frame is a counted drop.
    let (mut none, line) = component::DetectorComponent::from_settings(|k: &str| (k == "YOLO_MODEL").then(|| "/nonexistent/pictograms.onnx".to_string()));
    assert!(!none.is_loaded() && line.starts_with("cannot start: ") && line.contains("/nonexistent/pictograms.onnx"), "{line}");
    let why = none.on_input("image", image(96, 64).to_arrow().as_ref(), 2.0).unwrap_err();
    assert_eq!(why.kind, "model-not-loaded");
    let (_, unset) = component::DetectorComponent::from_settings(|_| None);
    assert!(unset.contains("YOLO_MODEL") && unset.contains("required, and not set"), "{unset}");
}
