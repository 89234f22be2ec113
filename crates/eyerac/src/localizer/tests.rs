use super::*;
use crate::schema::Transform;

/// The camera model's transforms on known points: `a_from_b` maps b's
/// coordinates into a.
#[test]
fn the_camera_infos_transforms_map_known_points_the_way_their_names_say() {
    let k = Intrinsics { width: 640, height: 480, fx: 386.0, fy: 386.0, ppx: 320.0, ppy: 240.0, model: "none".into(), coeffs: vec![0.0; 5] };
    // The depth camera 59 mm to the colour camera's left (−x), turned 90° about z.
    let quarter = std::f64::consts::FRAC_1_SQRT_2;
    let info = CameraInfo {
        color: k.clone(),
        depth: k,
        color_from_depth: Transform { translation: Vector3 { x: -0.059, y: 0.0, z: 0.0 }, rotation: Quaternion { x: 0.0, y: 0.0, z: quarter, w: quarter } },
        depth_scale: 0.001,
        base_from_camera: Some(Pose { position: Vector3 { x: 0.1, y: 0.2, z: 0.5 }, orientation: Quaternion { x: 0.0, y: 0.0, z: 0.0, w: 1.0 } }),
        ..Default::default()
    };
    let geom = RgbdGeometry::from_camera_info(&info).unwrap();
    // The depth camera's origin is where it sits in the colour frame;
    // its x axis is the colour frame's y (turned 90°).
    assert!((geom.color_from_depth * P3::origin() - P3::new(-0.059, 0.0, 0.0)).norm() < 1e-12);
    assert!((geom.color_from_depth * P3::new(1.0, 0.0, 0.0) - P3::new(-0.059, 1.0, 0.0)).norm() < 1e-12);
    // The colour camera's origin in the base frame is its position there.
    let base_from_camera = iso_of_pose(info.base_from_camera.as_ref().unwrap()).unwrap();
    assert!((base_from_camera * P3::new(0.0, 0.0, 1.0) - P3::new(0.1, 0.2, 1.5)).norm() < 1e-12);
    assert_eq!(pose_of_iso(&base_from_camera), *info.base_from_camera.as_ref().unwrap());
}

/// The localizer as a dataflow component: a malformed message or an
/// unknown input is a counted drop naming it, never a goal; inputs that
/// only feed its buffers send nothing.
#[test]
fn the_localizer_component_drops_what_it_cannot_read_and_sends_nothing_unasked() {
    use crate::component::Component;
    use crate::schema::{Message, Selection};
    let catalog = crate::catalog::Catalog::load(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../config/tasks.yml")).unwrap();
    let mut c = service::LocalizerService::new(service::ServiceConfig::default(), catalog);
    // A Selection where a match result belongs.
    let wrong = Selection::default().to_arrow();
    let e = c.on_input("match_result", wrong.as_ref(), 1.0).unwrap_err();
    assert_eq!(e.kind, "bad-input");
    assert!(e.why.starts_with("match_result: "), "{}", e.why);
    let e = c.on_input("elsewhere", wrong.as_ref(), 1.0).unwrap_err();
    assert!(e.why.contains("elsewhere") && e.why.contains("unexpected"), "{}", e.why);
    // A tick with nothing waiting sends nothing.
    let r = c.on_input("tick", wrong.as_ref(), 2.0).unwrap();
    assert!(r.sent.is_empty() && r.log.is_empty() && r.dropped.is_empty(), "{r:?}");
}
