//! dora node: the reference robot (a simulated arm), the action server the
//! localizer sends goals to. Inputs `goal` (TaskGoal), `cancel`
//! (GoalCancel), `heartbeat` (Heartbeat, the gaze cursor's dead-man
//! signal), `tick` (50 ms or faster); outputs `goal_status`, `arm_state`
//! (each tick). A running goal that hears no heartbeat for
//! `ARM_HEARTBEAT_TIMEOUT_S` (0: no supervisor, for test rigs that drive the
//! arm without a gaze cursor) is halted and reported aborted; targets
//! outside `EYERAC_WORKSPACE_M` are refused. A real arm node replaces it by
//! keeping these ids and types (docs/robot-interface.md). Logic and
//! settings in `eyerac::robot` (`SimArm`, its `Component`; `ArmConfig`).

use std::path::PathBuf;

use eyerac::robot::{ArmConfig, SimArm};
use eyerac::settings::{SettingError, Settings};
use eyerac_sim::scene::scenario::arm_poses;
use eyerac_sim::scene::spec::ScenarioSpec;
use eyre::eyre;

/// The arm's settings, and the scenario whose arm pose (base → end
/// effector) it holds.
fn read(s: &Settings) -> Result<(Option<PathBuf>, ArmConfig), SettingError> {
    let scenario = s.optional("ROBOT_SCENARIO", "a scenario whose arm pose the arm holds (unset: the base's origin)").map(PathBuf::from);
    Ok((scenario, ArmConfig::read(s)?))
}

fn main() -> eyre::Result<()> {
    let about = "Simulated arm: checks reach, runs one task goal at a time";
    let given = eyerac_node::args::from_process(env!("CARGO_PKG_NAME"), about, &eyerac::settings::declared_by(read));
    let (scenario, mut cfg) = read(&Settings::new(given))?;
    if let Some(p) = &scenario {
        cfg.home = arm_poses(&ScenarioSpec::load(p).map_err(|e| eyre!(e))?).0;
    }
    let heartbeat = cfg.contract.heartbeat_timeout_s.map_or("NO dead-man heartbeat (ARM_HEARTBEAT_TIMEOUT_S=0)".to_string(), |t| format!("halts after {t:.2} s without a heartbeat"));
    eprintln!("robot-sim: reach {:.3} m, {:.2} m/s, task {:.1} s, {heartbeat}", cfg.max_reach_m, cfg.speed_m_s, cfg.task_s);
    eyerac_node::run(SimArm::new(cfg))
}
