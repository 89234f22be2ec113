//! dora node: the arm adapter for dora-hub's OpenArm stack. Keeps the arm
//! contract (docs/robot-interface.md: `goal`, `cancel`, `heartbeat` in;
//! `goal_status`, `arm_state` out) and drives `dora-openarm-ik` with a
//! pose target each `tick` (20 ms: the IK node's 50 Hz) until
//! `dora-openarm-fk`'s `hand_pose` shows the hand within tolerance.
//! Logic in `eyerac::robot::openarm` (its `Component`); this file reads the
//! settings. The node's README has the table.

use clap::Parser;
use eyerac::robot::openarm::{OpenArm, OpenArmConfig};
use eyerac::robot::{Contract, DEFAULT_HEARTBEAT_TIMEOUT_S};
use eyre::eyre;

#[derive(Parser, Debug)]
#[command(version, about = "Drives dora-hub's OpenArm IK/MuJoCo/FK stack from EyeRAC task goals")]
struct Args {
    /// arm_origin → base: x,y,z (m), roll,pitch,yaw (degrees): where the arm stands.
    #[arg(long, env = "OPENARM_BASE_FROM_ARM", default_value = "0,0,0,0,0,0")]
    base_from_arm: String,
    /// Targets farther than this from the right shoulder are refused, metres.
    #[arg(long, env = "OPENARM_MAX_REACH_M", default_value_t = 0.42)]
    max_reach_m: f64,
    /// The hand this close to the target has reached it, metres.
    #[arg(long, env = "OPENARM_TOLERANCE_M", default_value_t = 0.01)]
    tolerance_m: f64,
    /// The hand's speed limit along its path, m/s.
    #[arg(long, env = "OPENARM_MAX_SPEED_M_S", default_value_t = 0.2)]
    max_speed_m_s: f64,
    /// Once at the target, the task's own time (the hand holds; the goal runs), seconds.
    #[arg(long, env = "OPENARM_TASK_S", default_value_t = 2.0)]
    task_s: f64,
    /// A goal not reached by then fails and the arm stops, seconds.
    #[arg(long, env = "OPENARM_GOAL_TIMEOUT_S", default_value_t = 20.0)]
    goal_timeout_s: f64,
    /// Halt a running goal after this long without a heartbeat, seconds (0: never).
    #[arg(long, env = "ARM_HEARTBEAT_TIMEOUT_S", default_value_t = DEFAULT_HEARTBEAT_TIMEOUT_S)]
    heartbeat_timeout_s: f64,
}

fn config(args: &Args) -> eyre::Result<OpenArmConfig> {
    let base_from_arm = eyerac::transforms::parse_pose6(&args.base_from_arm).map_err(|e| eyre!("OPENARM_BASE_FROM_ARM={:?}: {e}", args.base_from_arm))?;
    let contract = Contract {
        workspace: eyerac::workspace::Workspace::from_env().map_err(|e| eyre!(e))?,
        heartbeat_timeout_s: Contract::heartbeat_from_seconds(args.heartbeat_timeout_s).map_err(|e| eyre!(e))?,
        ..Contract::default()
    };
    let cfg = OpenArmConfig {
        contract,
        base_from_arm,
        max_reach_m: args.max_reach_m,
        tolerance_m: args.tolerance_m,
        goal_timeout_s: args.goal_timeout_s,
        max_speed_m_s: args.max_speed_m_s,
        task_s: args.task_s,
        ..Default::default()
    };
    if !(cfg.max_reach_m > cfg.min_reach_m && cfg.tolerance_m > 0.0 && cfg.goal_timeout_s > 0.0 && cfg.max_speed_m_s > 0.0 && cfg.task_s >= 0.0) {
        return Err(eyre!(
            "OPENARM_MAX_REACH_M, OPENARM_TOLERANCE_M, OPENARM_GOAL_TIMEOUT_S and OPENARM_MAX_SPEED_M_S must be positive, OPENARM_TASK_S not negative (reach above {} m)",
            cfg.min_reach_m
        ));
    }
    Ok(cfg)
}

fn main() -> eyre::Result<()> {
    let args = Args::parse();
    let cfg = config(&args)?;
    let t = cfg.base_from_arm.translation;
    eprintln!(
        "openarm-adapter: arm origin at ({:.3}, {:.3}, {:.3}) m in the base frame, reach {:.2} m, {:.2} m/s, tolerance {:.1} cm, task {:.1} s, {}",
        t.x,
        t.y,
        t.z,
        cfg.max_reach_m,
        cfg.max_speed_m_s,
        cfg.tolerance_m * 100.0,
        cfg.task_s,
        cfg.contract.heartbeat_timeout_s.map_or("NO dead-man heartbeat (ARM_HEARTBEAT_TIMEOUT_S=0)".to_string(), |s| format!("halts after {s:.2} s without a heartbeat"))
    );
    eyerac_node::run(OpenArm::new(cfg))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_setting_reaches_the_adapters_config() {
        let args = Args::parse_from([
            "eyerac-openarm-adapter",
            "--base-from-arm",
            "0.45,0.134,0.30,0,0,90",
            "--max-reach-m",
            "0.4",
            "--tolerance-m",
            "0.02",
            "--max-speed-m-s",
            "0.1",
            "--task-s",
            "7",
            "--goal-timeout-s",
            "9",
            "--heartbeat-timeout-s",
            "0",
        ]);
        let cfg = config(&args).unwrap();
        assert!((cfg.base_from_arm.translation.vector - nalgebra::Vector3::new(0.45, 0.134, 0.30)).norm() < 1e-12);
        assert!((cfg.base_from_arm.rotation.euler_angles().2 - std::f64::consts::FRAC_PI_2).abs() < 1e-9);
        assert_eq!((cfg.max_reach_m, cfg.tolerance_m, cfg.max_speed_m_s, cfg.task_s, cfg.goal_timeout_s), (0.4, 0.02, 0.1, 7.0, 9.0));
        assert_eq!(cfg.contract.heartbeat_timeout_s, None);
        for bad in [["--task-s=-1"], ["--max-speed-m-s=0"], ["--base-from-arm=1,2,3"]] {
            let a = Args::parse_from(["eyerac-openarm-adapter", bad[0]]);
            assert!(config(&a).is_err(), "{bad:?}");
        }
    }
}
