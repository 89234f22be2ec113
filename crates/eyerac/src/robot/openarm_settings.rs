//! The OpenArm adapter's settings (nodes/openarm-adapter's README table).

use super::OpenArmConfig;
use crate::robot::Contract;
use crate::settings::{Declared, SettingError, Settings};

impl OpenArmConfig {
    /// From the `OPENARM_*` settings and the arm contract's
    /// (nodes/openarm-adapter's README table), any missing one at its
    /// default; a bad one, or a rule between them broken, names it.
    pub fn from_settings(get: impl Fn(&str) -> Option<String>) -> Result<Self, SettingError> {
        Self::read(&Settings::new(get))
    }

    /// The settings it reads.
    pub fn settings() -> Vec<Declared> {
        crate::settings::declared_by(Self::read)
    }

    fn read(s: &Settings) -> Result<Self, SettingError> {
        let d = Self::default();
        let pose = |v: &str| crate::transforms::parse_pose6(v).map_err(|e| SettingError::new("OPENARM_BASE_FROM_ARM", v, e.to_string()));
        let cfg = Self {
            base_from_arm: s
                .custom(
                    "OPENARM_BASE_FROM_ARM",
                    "x,y,z,roll,pitch,yaw",
                    &crate::transforms::format_pose6(&d.base_from_arm),
                    "where the arm stands: its origin in the base frame (m, degrees about x, y, z)",
                    pose,
                )?
                .unwrap_or(d.base_from_arm),
            max_reach_m: s.number("OPENARM_MAX_REACH_M", d.max_reach_m, "targets farther than this from the right shoulder are refused (`unreachable`)")?,
            tolerance_m: s.number("OPENARM_TOLERANCE_M", d.tolerance_m, "the hand this near the target has reached it")?,
            max_speed_m_s: s.number("OPENARM_MAX_SPEED_M_S", d.max_speed_m_s, "the hand's speed limit along its path")?,
            task_s: s.number("OPENARM_TASK_S", d.task_s, "once at the target, the task's own time (grasp, bring: the task operators' part); the hand holds and the goal still runs")?,
            goal_timeout_s: s.number("OPENARM_GOAL_TIMEOUT_S", d.goal_timeout_s, "a goal not reached by then fails and the arm stops")?,
            contract: Contract::read(s)?,
            ..d
        };
        let rules = [
            ("OPENARM_MAX_REACH_M", cfg.max_reach_m, cfg.max_reach_m > cfg.min_reach_m, format!("above the arm's {} m least reach", cfg.min_reach_m)),
            ("OPENARM_TOLERANCE_M", cfg.tolerance_m, cfg.tolerance_m > 0.0, "positive".into()),
            ("OPENARM_GOAL_TIMEOUT_S", cfg.goal_timeout_s, cfg.goal_timeout_s > 0.0, "positive".into()),
            ("OPENARM_MAX_SPEED_M_S", cfg.max_speed_m_s, cfg.max_speed_m_s > 0.0, "positive".into()),
            ("OPENARM_TASK_S", cfg.task_s, cfg.task_s >= 0.0, "not negative".into()),
        ];
        crate::settings::check_rules(rules)?;
        Ok(cfg)
    }
}
