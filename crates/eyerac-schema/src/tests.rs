use std::sync::Arc;

use arrow_array::{Array, ArrayRef, Float64Array, StringArray, StructArray, UInt32Array};
use arrow_schema::{DataType, Field, Fields};

use super::*;

fn frame(cam: &str, i: u64) -> FrameRef {
    FrameRef { camera_id: cam.into(), frame_index: i, timestamp: 12.5 + i as f64, host_timestamp: 1.7e9 }
}

fn image(w: u32, h: u32) -> Image {
    let data: Vec<u8> = (0..w * h * 3).map(|i| (i % 251) as u8).collect();
    Image { width: w, height: h, encoding: "bgr8".into(), data: Buffer::from_vec(data), frame: frame("world", 3) }
}

fn bbox(label: &str) -> BoundingBox {
    BoundingBox { x: 10.5, y: 20.0, width: 30.0, height: 40.25, confidence: 0.9, label: label.into() }
}

fn round_trip<T: Message + std::fmt::Debug + PartialEq>(msg: &T) {
    let arrow = msg.to_arrow();
    assert_eq!(arrow.data_type(), &T::data_type(), "{} type is stable", T::URN);
    let back = T::from_arrow(arrow.as_ref()).expect("round trip");
    assert_eq!(&back, msg);
}

#[test]
fn every_message_round_trips() {
    round_trip(&image(4, 3));
    round_trip(&DepthImage { width: 2, height: 2, encoding: "mono16".into(), data: Buffer::from_vec(vec![1u8, 0, 2, 0, 0, 0, 255, 255]), depth_scale: 0.001, frame: frame("robot", 9) });
    let intr = Intrinsics { width: 640, height: 480, fx: 380.0, fy: 381.0, ppx: 320.5, ppy: 240.5, model: "brown_conrady".into(), coeffs: vec![0.1, -0.2, 0.0, 0.001, 0.0] };
    let pose = Pose { position: Vector3 { x: 0.1, y: 0.2, z: 0.3 }, orientation: Quaternion { x: 0.0, y: 0.0, z: std::f64::consts::FRAC_1_SQRT_2, w: std::f64::consts::FRAC_1_SQRT_2 } };
    for base_from_camera in [None, Some(pose)] {
        round_trip(&CameraInfo {
            camera_id: "robot".into(),
            color: intr.clone(),
            depth: Intrinsics { model: "none".into(), coeffs: vec![], ..intr.clone() },
            color_from_depth: Transform { translation: Vector3 { x: -0.059, y: 0.0, z: 0.0 }, ..Default::default() },
            depth_scale: 0.001,
            base_from_camera,
            timestamp: 3.0,
        });
    }
    for boxes in [vec![], vec![bbox("cup")], vec![bbox("cup"), bbox("bottle")]] {
        let class_ids = (0..boxes.len() as u32).collect();
        round_trip(&Detections { boxes, class_ids, frame: frame("robot", 1), image_width: 640, image_height: 480, model: "objects@1".into() });
    }
    round_trip(&Fixation { id: 7, timestamp: 100.0, host_timestamp: 1.7e9, norm_x: -3.5, norm_y: 1.25, duration_ms: 300.5, dispersion_deg: 1.2, confidence: 0.95, method: "2d gaze".into() });
    for kind in CueKind::ALL {
        round_trip(&Cue { kind, task: "fill-cup".into(), text: "look at the cup to fill".into(), selection_id: 4, timestamp: 9.5 });
    }
    round_trip(&GoalCancel { goal_id: goal_id_for(3), reason: "stop pictogram".into(), timestamp: 1.5 });
    round_trip(&Heartbeat { goal_id: goal_id_for(3), timestamp: 2.5 });
    assert_eq!(selection_of_goal(&goal_id_for(77)), Some(77));
    assert_eq!(selection_of_goal("goal-77"), None);
    round_trip(&Gaze { topic: "gaze.3d.01.".into(), timestamp: 1.0, host_timestamp: 2.0, norm_x: 0.1, norm_y: 0.9, confidence: 0.8 });
    for secondary_cutout in [None, Some(image(2, 2))] {
        round_trip(&Selection {
            selection_id: 4,
            task: "fill-cup".into(),
            allowed_classes: vec!["bottle".into()],
            pictogram: bbox("fill-cup"),
            cutout: image(5, 4),
            cutout_x: 3,
            cutout_y: 0,
            fixation_id: 7,
            dwell_ms: 812.0,
            dwell_end_host: 1797195440.25,
            deadline_host: 1797195455.5,
            secondary_classes: vec!["cup".into(), "mug".into()],
            secondary_cutout,
            producer: "eyerac-gaze-cursor 0.1.0 build 0a1b2c3d loaded 1797195437.144".into(),
        });
    }
    round_trip(&MatchResult {
        selection_id: 4,
        task: "drink".into(),
        role: ObjectRole::Primary,
        method: Some(MatchMethod::Comparative),
        object: Ok((bbox("cup"), 41)),
        good_matches: 23,
        inliers: 17,
        score: 17.0,
        robot_frame: frame("robot", 8),
        deadline_host: 1797195455.5,
        card: Some([[101.5, 40.0], [130.0, 41.0], [129.0, 70.25], [100.0, 69.0]]),
        producer: "eyerac-matcher 0.1.0 build 0a1b2c3d loaded 1797195437.144".into(),
    });
    round_trip(&MatchResult { role: ObjectRole::Secondary, method: Some(MatchMethod::InTheWild), object: Err("too few inliers (3 < 8)".into()), ..Default::default() });
    round_trip(&MatchResult::default());
    for secondary_target in [None, Some(pose)] {
        round_trip(&TaskGoal {
            goal_id: "g-4".into(),
            selection_id: 4,
            task: "drink".into(),
            frame_id: "base".into(),
            target: pose,
            extent: Vector3 { x: 0.08, y: 0.08, z: 0.1 },
            points: PointCloud::from_points(&[[0.1, 0.2, 0.3], [0.4, 0.5, 0.6]]),
            secondary_target,
            timestamp: 5.0,
            deadline_host: 20.0,
        });
    }
    for status in [GoalState::Accepted, GoalState::Executing, GoalState::Succeeded, GoalState::Aborted, GoalState::Canceled] {
        round_trip(&GoalStatus { goal_id: "g-4".into(), status, message: "ok".into(), timestamp: 1.0 });
    }
}

#[test]
fn image_data_is_not_copied_on_read() {
    let img = image(64, 48);
    let arrow = img.to_arrow();
    let back = Image::from_arrow(arrow.as_ref()).unwrap();
    assert_eq!(back.data.as_ptr(), img.data.as_ptr(), "reader slices the sender's buffer");
}

#[test]
fn image_superset_of_std_image() {
    // std/media/v1/Image fields keep their std types at the top level.
    let DataType::Struct(fields) = Image::data_type() else { panic!() };
    let ty = |n: &str| fields.find(n).map(|(_, f)| f.data_type().clone());
    assert_eq!(ty("width"), Some(DataType::UInt32));
    assert_eq!(ty("height"), Some(DataType::UInt32));
    assert_eq!(ty("encoding"), Some(DataType::Utf8));
    assert_eq!(ty("data"), Some(DataType::LargeBinary));
}

#[test]
fn validate_rejects_truncated_and_unknown_images() {
    let mut img = image(4, 3);
    img.validate().unwrap();
    img.data = img.data.slice_with_length(0, 35);
    assert!(matches!(img.validate(), Err(SchemaError::Invalid { field, .. }) if field == "data"));
    let mut img = image(4, 3);
    img.encoding = "yuv422".into();
    assert!(img.validate().is_err());
    let mut img = image(4, 3);
    img.width = 0;
    assert!(img.validate().is_err());
}

#[test]
fn depth_lookup_is_bounds_checked() {
    let d = DepthImage { width: 2, height: 1, encoding: "mono16".into(), data: Buffer::from_vec(vec![0x10u8, 0x27, 0, 0]), depth_scale: 0.001, frame: frame("robot", 0) };
    d.validate().unwrap();
    assert_eq!(d.raw_at(0, 0), Some(10_000));
    assert_eq!(d.raw_at(1, 0), Some(0));
    assert_eq!(d.raw_at(2, 0), None);
    assert_eq!(d.raw_at(0, 1), None);
}

#[test]
fn foreign_arrays_are_errors_not_panics() {
    let not_struct: ArrayRef = Arc::new(UInt32Array::from(vec![1, 2]));
    assert!(matches!(Fixation::from_arrow(not_struct.as_ref()), Err(SchemaError::NotStruct(_))));

    let two_rows = StructArray::new(Fields::from(vec![Field::new("id", DataType::Float64, true)]), vec![Arc::new(Float64Array::from(vec![1.0, 2.0])) as ArrayRef], None);
    assert_eq!(Fixation::from_arrow(&two_rows), Err(SchemaError::RowCount(2)));

    let missing = StructArray::new(Fields::from(vec![Field::new("id", DataType::UInt64, true)]), vec![Arc::new(arrow_array::UInt64Array::from(vec![1])) as ArrayRef], None);
    assert_eq!(Fixation::from_arrow(&missing), Err(SchemaError::Missing("timestamp".into())));

    let wrong = StructArray::new(Fields::from(vec![Field::new("id", DataType::Utf8, true)]), vec![Arc::new(StringArray::from(vec!["7"])) as ArrayRef], None);
    assert!(matches!(Fixation::from_arrow(&wrong), Err(SchemaError::WrongType { .. })));

    let null = StructArray::new(Fields::from(vec![Field::new("id", DataType::UInt64, true)]), vec![Arc::new(arrow_array::UInt64Array::from(vec![None])) as ArrayRef], None);
    assert_eq!(Fixation::from_arrow(&null), Err(SchemaError::Null("id".into())));
}

#[test]
fn nested_errors_name_the_path() {
    let mut sel = Selection { cutout: image(2, 2), ..Default::default() };
    sel.pictogram = bbox("drink");
    let arrow = sel.to_arrow();
    let s = arrow.as_any().downcast_ref::<StructArray>().unwrap();
    // Replace the cutout's frame with a struct lacking `frame_index`.
    let (fields, mut cols, _) = s.clone().into_parts();
    let i = fields.find("cutout").unwrap().0;
    let cutout = cols[i].as_any().downcast_ref::<StructArray>().unwrap().clone();
    let (cf, mut ccols, _) = cutout.into_parts();
    let j = cf.find("frame").unwrap().0;
    let bad_frame = StructArray::new(Fields::from(vec![Field::new("camera_id", DataType::Utf8, true)]), vec![Arc::new(StringArray::from(vec!["world"])) as ArrayRef], None);
    let mut cf: Vec<Field> = cf.iter().map(|f| f.as_ref().clone()).collect();
    cf[j] = Field::new("frame", bad_frame.data_type().clone(), true);
    ccols[j] = Arc::new(bad_frame);
    let cutout = StructArray::new(Fields::from(cf), ccols, None);
    let mut fv: Vec<Field> = fields.iter().map(|f| f.as_ref().clone()).collect();
    fv[i] = Field::new("cutout", cutout.data_type().clone(), true);
    cols[i] = Arc::new(cutout);
    let broken = StructArray::new(Fields::from(fv), cols, None);
    assert_eq!(Selection::from_arrow(&broken), Err(SchemaError::Missing("cutout.frame.frame_index".into())));
}

#[test]
fn a_match_result_card_needs_four_finite_corners() {
    let m = MatchResult { card: Some([[1.0, 2.0]; 4]), ..Default::default() };
    let arrow = m.to_arrow();
    let (fields, mut cols, _) = arrow.as_any().downcast_ref::<StructArray>().unwrap().clone().into_parts();
    let i = fields.find("card").unwrap().0;
    for bad in [vec![1.0, 2.0, 3.0], vec![f64::NAN; 8]] {
        let row = Row::new().f64s("card", &bad).finish();
        cols[i] = row.column(0).clone();
        let broken = StructArray::new(fields.clone(), cols.clone(), None);
        assert!(matches!(MatchResult::from_arrow(&broken), Err(SchemaError::Invalid { field, .. }) if field == "card"), "{bad:?}");
    }
}

#[test]
fn detections_with_mismatched_class_ids_are_rejected() {
    let d = Detections { boxes: vec![bbox("cup")], class_ids: vec![], ..Default::default() };
    assert!(matches!(
        Detections::from_arrow(d.to_arrow().as_ref()),
        Err(SchemaError::Invalid { field, .. }) if field == "class_ids"
    ));
}

#[test]
fn point_cloud_checks_its_length() {
    let pc = PointCloud { points: Buffer::from_vec(vec![0u8; 11]), width: 1, height: 1 };
    assert!(pc.to_points().is_err());
    let pc = PointCloud::from_points(&[[1.0, -2.0, 3.5]]);
    assert_eq!(pc.to_points().unwrap(), vec![[1.0, -2.0, 3.5]]);
}

#[test]
fn a_header_claiming_a_huge_size_is_an_error_not_a_panic() {
    let mut img = image(4, 3);
    (img.width, img.height) = (u32::MAX, u32::MAX);
    assert!(img.validate().unwrap_err().to_string().contains("does not fit"), "bgr8: 3 · (2³²−1)² overflows usize");
    let d = DepthImage { width: u32::MAX, height: u32::MAX, encoding: "mono16".into(), data: Buffer::from_vec(vec![0u8; 8]), depth_scale: 0.001, frame: frame("robot", 1) };
    assert!(d.validate().is_err());
    assert_eq!(d.raw_at(u32::MAX - 1, u32::MAX - 1), None, "no overflow looking a pixel up in an unvalidated image");
    let pc = PointCloud { points: Buffer::from_vec(vec![0u8; 12]), width: u32::MAX, height: u32::MAX };
    assert!(pc.to_points().is_err());
    assert_eq!(buffer_len(u32::MAX, u32::MAX, 1), Some((u32::MAX as usize).pow(2)));
    assert_eq!(buffer_len(u32::MAX, u32::MAX, 2), None);
}

#[test]
fn iou_of_boxes_by_corner_and_size() {
    assert!((iou_xywh([0.0, 0.0, 10.0, 10.0], [5.0, 0.0, 10.0, 10.0]) - 50.0 / 150.0).abs() < 1e-12);
    assert_eq!(iou_xywh([0.0, 0.0, 10.0, 10.0], [20.0, 0.0, 10.0, 10.0]), 0.0);
    assert_eq!(iou_xywh([0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0]), 0.0);
    // A box inside another: its area over the other's.
    let (outer, inner) = (BoundingBox { width: 84.0, height: 165.0, ..bbox("bottle") }, BoundingBox { width: 60.0, height: 89.0, ..bbox("cup") });
    assert!((outer.iou(&inner) - (60.0 * 89.0) / (84.0 * 165.0)).abs() < 1e-6);
    assert_eq!(outer.iou(&inner), inner.iou(&outer));
}
