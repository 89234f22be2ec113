//! dora node: the arm adapter for dora-hub's OpenArm stack. Keeps the arm
//! contract (docs/robot-interface.md: `goal`, `cancel`, `heartbeat` in;
//! `goal_status`, `arm_state` out) and drives `dora-openarm-ik` with a
//! pose target each `tick` (20 ms: the IK node's 50 Hz) until
//! `dora-openarm-fk`'s `hand_pose` shows the hand within tolerance.
//! Logic and settings (declared there: this node's flags and the README's
//! table) in `eyerac::robot::openarm` (its `Component`).

use eyerac::robot::openarm::{OpenArm, OpenArmConfig};
use eyre::eyre;

fn main() -> eyre::Result<()> {
    let about = "Drives dora-hub's OpenArm IK/MuJoCo/FK stack from EyeRAC task goals";
    let given = eyerac_node::args::from_process(env!("CARGO_PKG_NAME"), about, &OpenArmConfig::settings());
    let cfg = OpenArmConfig::from_settings(given).map_err(|e| eyre!(e))?;
    let t = cfg.base_from_arm.translation;
    let heartbeat = cfg.contract.heartbeat_timeout_s.map_or("NO dead-man heartbeat (ARM_HEARTBEAT_TIMEOUT_S=0)".to_string(), |s| format!("halts after {s:.2} s without a heartbeat"));
    eprintln!(
        "openarm-adapter: arm origin at ({:.3}, {:.3}, {:.3}) m in the base frame, reach {:.2} m, {:.2} m/s, tolerance {:.1} cm, task {:.1} s, {heartbeat}",
        t.x,
        t.y,
        t.z,
        cfg.max_reach_m,
        cfg.max_speed_m_s,
        cfg.tolerance_m * 100.0,
        cfg.task_s,
    );
    eyerac_node::run(OpenArm::new(cfg))
}
