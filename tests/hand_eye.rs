//! The hand-eye calibration as an integrator runs it, on rendered views:
//! `eyerac-scene hand-eye-views` (the default board on SU1's table, seen
//! by its robot camera from arm poses around it), then
//! `eyerac-localize hand-eye --write` on a copy of dataflow.yml. The
//! camera mount it finds is the scenario's within 3 mm and 0.5°, and the
//! localizer takes the line it wrote.

use std::process::Command;

use eyerac::transforms::{parse_pose6, pose_from};
use eyerac_system_tests::{binary, repo_root};

#[test]
fn the_hand_eye_command_finds_the_simulated_camera_mount_and_sets_it_for_the_localizer() {
    let dir = std::env::temp_dir().join(format!("eyerac-hand-eye-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let views = dir.join("views");
    let st = Command::new(binary("eyerac-scene")).current_dir(repo_root()).args(["hand-eye-views", "scenarios/su1.yml", "--views", "10", "--out"]).arg(&views).status().unwrap();
    assert!(st.success());
    let dataflow = dir.join("dataflow.yml");
    std::fs::copy(repo_root().join("dataflow.yml"), &dataflow).unwrap();
    let o = Command::new(binary("eyerac-localize")).args(["hand-eye"]).arg(&views).arg("--write").arg(&dataflow).output().unwrap();
    let text = String::from_utf8_lossy(&o.stdout).to_string() + &String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{text}");
    // The truth: SU1's mount (scenarios/su1.yml robot.hand_eye).
    let truth = pose_from([0.0, 0.032, 0.058], [0.0, 0.0, -90.0]);
    let setting = text.lines().find_map(|l| l.strip_prefix("LOCALIZER_HAND_EYE=")).unwrap_or_else(|| panic!("{text}"));
    let found = parse_pose6(setting).unwrap();
    let off = truth.inverse() * found;
    assert!(off.translation.vector.norm() < 0.003 && off.rotation.angle().to_degrees() < 0.5, "{setting} against the truth: {text}");
    // Written where the localizer reads it, the rest of the file as it was.
    let (before, after) = (std::fs::read_to_string(repo_root().join("dataflow.yml")).unwrap(), std::fs::read_to_string(&dataflow).unwrap());
    assert_eq!(after.lines().count(), before.lines().count() + usize::from(!before.contains("LOCALIZER_HAND_EYE:")));
    let yaml: serde_yaml::Value = serde_yaml::from_str(&after).unwrap();
    let node = yaml["nodes"].as_sequence().unwrap().iter().find(|n| n["id"].as_str() == Some("localizer")).unwrap();
    let env = |k: &str| node["env"][k].as_str().map(str::to_string);
    let cfg = eyerac::localizer::service::ServiceConfig::from_settings(env).unwrap();
    let mount = cfg.ee_from_camera.expect("the localizer takes the mount from arm_state now");
    assert!((mount.inverse() * found).translation.vector.norm() < 1e-9);
    std::fs::remove_dir_all(&dir).unwrap();
}
