//! dora node: the reference robot (a simulated arm), the action server the
//! localizer sends goals to. Inputs `goal` (TaskGoal), `cancel`
//! (GoalCancel), `heartbeat` (Heartbeat, the gaze cursor's dead-man
//! signal), `tick` (50 ms or faster); outputs `goal_status`, `arm_state`
//! (each tick). A running goal that hears no heartbeat for
//! `ARM_HEARTBEAT_TIMEOUT_S` (0.35 s; 0: no supervisor, for test rigs that
//! drive the arm without a gaze cursor) is halted and reported aborted.
//! A real arm node replaces it by keeping these ids and types
//! (docs/robot-interface.md). Logic in `eyerac::robot` (`SimArm`, its
//! `Component`). Targets outside
//! `EYERAC_WORKSPACE_M` (the localizer's workspace too) are refused.

use std::path::PathBuf;

use clap::Parser;
use eyerac::robot::{ArmConfig, Contract, SimArm};
use eyerac_sim::scene::scenario::arm_poses;
use eyerac_sim::scene::spec::ScenarioSpec;
use eyre::eyre;

#[derive(Parser, Debug)]
#[command(version, about = "Simulated arm: checks reach, runs one task goal at a time")]
struct Args {
    /// Scenario whose arm pose (base → end effector) the arm holds.
    #[arg(long, env = "ROBOT_SCENARIO")]
    scenario: Option<PathBuf>,
    #[arg(long, env = "ROBOT_MAX_REACH_M", default_value_t = 0.902)]
    max_reach_m: f64,
    #[arg(long, env = "ROBOT_SPEED_M_S", default_value_t = 0.2)]
    speed_m_s: f64,
    #[arg(long, env = "ROBOT_TASK_S", default_value_t = 2.0)]
    task_s: f64,
    /// Halt a running goal after this long without a heartbeat, seconds (0: never).
    #[arg(long, env = "ARM_HEARTBEAT_TIMEOUT_S", default_value_t = eyerac::robot::DEFAULT_HEARTBEAT_TIMEOUT_S)]
    heartbeat_timeout_s: f64,
}

fn main() -> eyre::Result<()> {
    let args = Args::parse();
    let workspace = eyerac::workspace::Workspace::from_env().map_err(|e| eyre!(e))?;
    let heartbeat_timeout_s = Contract::heartbeat_from_seconds(args.heartbeat_timeout_s).map_err(|e| eyre!(e))?;
    let contract = Contract { workspace, heartbeat_timeout_s, ..Contract::default() };
    let mut cfg = ArmConfig { max_reach_m: args.max_reach_m, speed_m_s: args.speed_m_s, task_s: args.task_s, contract, ..Default::default() };
    if !(cfg.max_reach_m > cfg.min_reach_m && cfg.speed_m_s > 0.0 && cfg.task_s >= 0.0) {
        return Err(eyre!("reach, speed and task time must be positive"));
    }
    if let Some(p) = &args.scenario {
        cfg.home = arm_poses(&ScenarioSpec::load(p).map_err(|e| eyre!(e))?).0;
    }
    match cfg.contract.heartbeat_timeout_s {
        Some(t) => eprintln!("robot-sim: reach {:.3} m, {:.2} m/s, task {:.1} s, halts after {t:.2} s without a heartbeat", cfg.max_reach_m, cfg.speed_m_s, cfg.task_s),
        None => eprintln!("robot-sim: reach {:.3} m, {:.2} m/s, task {:.1} s; NO dead-man heartbeat (ARM_HEARTBEAT_TIMEOUT_S=0)", cfg.max_reach_m, cfg.speed_m_s, cfg.task_s),
    }
    eyerac_node::run(SimArm::new(cfg))
}
