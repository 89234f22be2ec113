//! Recorded session folders, written by the simulator (`eyerac-scene
//! render`) and read back by the production replay (eyerac::session).

use std::path::Path;

use eyerac::schema::FrameRef;
use eyerac::session::*;
use serde_json::json;

#[test]
fn camera_info_survives_the_json_round_trip_and_bad_files_are_refused() {
    let model = eyerac_sim::scene::rig::d455("d455-1280x720").unwrap();
    let pose = eyerac_sim::scene::camera::pose_from([0.1, 0.2, 0.4], [10.0, 20.0, 30.0]);
    let c = model.camera_info(Some(&pose), 0.0);
    assert_eq!(camera_info_from_json(&camera_info_json(&c)).unwrap(), c);
    let none = model.camera_info(None, 0.0);
    assert_eq!(camera_info_from_json(&camera_info_json(&none)).unwrap(), none);
    let mut broken = camera_info_json(&c);
    broken["color_from_depth"]["translation"] = json!([1.0, 2.0]);
    assert!(matches!(camera_info_from_json(&broken), Err(SessionError::CameraInfo(why)) if why.contains("translation")));
    // A folder recorded before the transforms were named `a_from_b`.
    let mut old = camera_info_json(&c);
    let m = old.as_object_mut().unwrap();
    let (e, p) = (m.remove("color_from_depth").unwrap(), m.remove("base_from_camera").unwrap());
    m.insert("depth_to_color".into(), e);
    m.insert("base_to_camera".into(), p);
    assert_eq!(camera_info_from_json(&old).unwrap(), c);
    assert!(matches!(RobotRecording::open(Path::new("/nonexistent")), Err(SessionError::Read { path, .. }) if path.ends_with("camera_info.json")));
}

#[test]
fn a_rendered_session_replays_the_frames_it_wrote() {
    let repo = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").canonicalize().unwrap();
    let s = eyerac_sim::scene::scenario::Scenario::load(&repo.join("scenarios/su1.yml"), &repo).unwrap();
    let dir = std::env::temp_dir().join(format!("eyerac-replay-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    eyerac_sim::scene::export::render_session(&s, &dir, 0.2, 5.0, 10.0, 100.0).unwrap();
    let rec = RobotRecording::open(&dir).unwrap();
    assert_eq!(rec.len(), 2);
    assert_eq!(rec.camera, s.camera_info(0.0));
    let (color, depth) = rec.frame(1, FrameRef { frame_index: 1, ..Default::default() }).unwrap();
    let (c0, d0, _) = s.robot_messages(1, 0.1, 0.0).unwrap();
    assert_eq!((color.data.as_slice(), depth.data.as_slice()), (c0.data.as_slice(), d0.data.as_slice()));
    color.validate().unwrap();
    depth.validate().unwrap();
    // A missing frame is an error naming the file.
    std::fs::remove_file(dir.join("robot/depth/000001.png")).unwrap();
    assert!(rec.frame(1, FrameRef::default()).unwrap_err().to_string().contains("000001.png"));
    std::fs::remove_dir_all(&dir).unwrap();
}
