//! The reference robot: a simulated arm that takes task goals the way a
//! real arm node must (see docs/robot-interface.md). It checks each goal
//! (frame, known task, finite target inside its reach), runs one goal at a
//! time, reports accepted → executing → succeeded, or aborted with the
//! reason, and honours cancels. It only keeps time: a goal "runs" for its
//! path length / speed + the task's time. Pure: the caller passes the clock.
//!
//! Dead-man rule: a running goal needs the gaze cursor's [`Heartbeat`]
//! (the user's stop path is alive); none for `heartbeat_timeout_s` halts
//! it, reported as aborted. Call [`SimArm::tick`] at least every 50 ms so
//! the halt comes within 0.5 s of the last heartbeat.

use super::{Contract, GoalGate, status, targets};
use crate::localizer::pose_of_iso;
use crate::schema::{ArmState, GoalCancel, GoalState, GoalStatus, Heartbeat, TaskGoal};
use crate::transforms::Iso;

#[derive(Debug, Clone, PartialEq)]
pub struct ArmConfig {
    /// Reach: targets between these distances from the shoulder, metres
    /// (Kinova Gen3: 0.902 m).
    pub max_reach_m: f64,
    pub min_reach_m: f64,
    /// Shoulder height above the base frame's origin.
    pub shoulder_z_m: f64,
    /// Targets below this height are under the table the arm stands on.
    pub min_z_m: f64,
    /// Tool speed and the time the task itself takes once there.
    pub speed_m_s: f64,
    pub task_s: f64,
    /// End effector → base while holding the camera for the user.
    pub home: Iso,
    pub contract: Contract,
}

impl Default for ArmConfig {
    fn default() -> Self {
        Self { max_reach_m: 0.902, min_reach_m: 0.12, shoulder_z_m: 0.24, min_z_m: -0.02, speed_m_s: 0.2, task_s: 2.0, home: Iso::identity(), contract: Contract::default() }
    }
}

impl ArmConfig {
    /// From the `ROBOT_*` settings and the arm contract's (the reference
    /// arm's node: nodes/robot-sim), any missing one at its default; its
    /// `home` is the caller's (a scenario's arm pose).
    pub fn read(s: &crate::settings::Settings) -> Result<Self, crate::settings::SettingError> {
        let d = Self::default();
        let cfg = Self {
            max_reach_m: s.number("ROBOT_MAX_REACH_M", d.max_reach_m, "targets farther than this from the shoulder are refused (a Kinova Gen3's reach)")?,
            speed_m_s: s.number("ROBOT_SPEED_M_S", d.speed_m_s, "the tool's speed along its path (a goal runs for its path length / speed + the task's time)")?,
            task_s: s.number("ROBOT_TASK_S", d.task_s, "once at the target, the task's own time")?,
            contract: Contract::read(s)?,
            ..d
        };
        let rules = [
            ("ROBOT_MAX_REACH_M", cfg.max_reach_m, cfg.max_reach_m > cfg.min_reach_m, "above the arm's least reach"),
            ("ROBOT_SPEED_M_S", cfg.speed_m_s, cfg.speed_m_s > 0.0, "positive"),
            ("ROBOT_TASK_S", cfg.task_s, cfg.task_s >= 0.0, "not negative"),
        ];
        crate::settings::check_rules(rules)?;
        Ok(cfg)
    }

    /// Why the arm cannot reach `p` (base frame), or None.
    fn unreachable(&self, p: &Iso) -> Option<String> {
        let t = p.translation.vector;
        let r = (t - nalgebra::Vector3::new(0.0, 0.0, self.shoulder_z_m)).norm();
        if r > self.max_reach_m {
            return Some(format!("{r:.2} m from the shoulder, beyond the {:.2} m reach", self.max_reach_m));
        }
        if r < self.min_reach_m {
            return Some(format!("{r:.2} m from the shoulder, inside the arm's own body"));
        }
        (t.z < self.min_z_m).then(|| format!("{:.2} m below the base", -t.z))
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct SimArm {
    cfg: ArmConfig,
    gate: GoalGate,
    /// When the running goal is done.
    done_at: f64,
}

impl SimArm {
    pub fn new(cfg: ArmConfig) -> Self {
        let gate = GoalGate::new(cfg.contract.clone());
        Self { cfg, gate, done_at: 0.0 }
    }

    pub fn on_goal(&mut self, g: &TaskGoal, now: f64) -> Vec<GoalStatus> {
        let cfg = &self.cfg;
        if let Err(refused) = self.gate.admit(g, now, |p| cfg.unreachable(p)) {
            return vec![refused];
        }
        // Out and back along straight lines, plus the task itself.
        let home = self.cfg.home.translation.vector;
        let mut path = 0.0;
        let mut at = home;
        for (_, p) in targets(g) {
            let t = nalgebra::Vector3::new(p.position.x, p.position.y, p.position.z);
            path += (t - at).norm();
            at = t;
        }
        path += (home - at).norm();
        self.done_at = now + path / self.cfg.speed_m_s + self.cfg.task_s;
        vec![
            status(&g.goal_id, GoalState::Accepted, format!("{} at [{:.3}, {:.3}, {:.3}]", g.task, g.target.position.x, g.target.position.y, g.target.position.z), now),
            status(&g.goal_id, GoalState::Executing, format!("{:.1} s", self.done_at - now), now),
        ]
    }

    pub fn on_cancel(&mut self, c: &GoalCancel, now: f64) -> Vec<GoalStatus> {
        self.gate.on_cancel(c, now).0
    }

    /// A heartbeat for the running goal (or for any, `*`) keeps it going;
    /// one for another goal keeps nothing alive.
    pub fn on_heartbeat(&mut self, h: &Heartbeat, now: f64) {
        self.gate.on_heartbeat(h, now);
    }

    pub fn tick(&mut self, now: f64) -> Vec<GoalStatus> {
        if let Some(halt) = self.gate.halt_if_silent(now) {
            return vec![halt.status];
        }
        if self.gate.running().is_some() && now >= self.done_at {
            return self.gate.finish(GoalState::Succeeded, "done", now).into_iter().map(|s| s.status).collect();
        }
        Vec::new()
    }

    pub fn busy(&self) -> bool {
        self.gate.running().is_some()
    }

    pub fn gate(&self) -> &GoalGate {
        &self.gate
    }

    /// The simulated arm holds the camera at its home pose throughout: the
    /// simulated robot camera's view is still.
    pub fn state(&self, now: f64) -> ArmState {
        ArmState { frame_id: self.cfg.contract.frame_id.clone(), ee_pose: pose_of_iso(&self.cfg.home), moving: self.busy(), goal_id: self.gate.goal_id(), timestamp: now }
    }
}

impl super::Arm for SimArm {
    fn on_goal(&mut self, g: &TaskGoal, now: f64) -> Vec<GoalStatus> {
        SimArm::on_goal(self, g, now)
    }
    fn on_cancel(&mut self, c: &GoalCancel, now: f64) -> Vec<GoalStatus> {
        SimArm::on_cancel(self, c, now)
    }
    fn on_heartbeat(&mut self, h: &Heartbeat, now: f64) {
        SimArm::on_heartbeat(self, h, now)
    }
}

/// The reference arm as a dataflow component (`nodes/robot-sim`): the
/// contract's inputs and `tick` in; `arm_state` each tick and every
/// `goal_status` (logged) out.
impl crate::component::Component for SimArm {
    fn name(&self) -> &'static str {
        "robot-sim"
    }

    fn on_input(&mut self, input: &str, data: &dyn arrow_array::Array, now: f64) -> Result<crate::component::Reaction, crate::component::Dropped> {
        use crate::component::{Dropped, Reaction};
        let mut r = Reaction::default();
        let statuses = match super::on_contract_input(self, input, data, now) {
            Some(statuses) => statuses.map_err(|e| Dropped::bad_input(input, e))?,
            None if input == "tick" => {
                r.send("arm_state", &self.state(now));
                self.tick(now)
            }
            None => return Err(Dropped::bad_input(input, "unexpected input")),
        };
        super::report_statuses(&mut r, statuses);
        Ok(r)
    }

    fn finish(&mut self) -> Result<crate::component::Reaction, crate::component::FinishError> {
        let g = self.gate();
        let line = format!("{} done, {} aborted ({} halted by the dead-man rule); longest heartbeat gap {:.0} ms", g.completed, g.aborted, g.halted, g.heartbeat_gap_max_s * 1e3);
        Ok(crate::component::Reaction { log: vec![line], ..Default::default() })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::test_goal as goal;
    use crate::schema::CANCEL_ALL;

    #[test]
    fn a_reachable_goal_runs_to_success_and_one_at_a_time() {
        // No supervisor: the heartbeat has its own test.
        let mut arm = SimArm::new(ArmConfig { contract: Contract { heartbeat_timeout_s: None, ..Contract::default() }, ..ArmConfig::default() });
        let s = arm.on_goal(&goal("selection-1", 0.5, 0.1, 0.05), 10.0);
        assert_eq!(s.iter().map(|s| s.status).collect::<Vec<_>>(), [GoalState::Accepted, GoalState::Executing]);
        assert!(arm.state(10.0).moving);
        let busy = arm.on_goal(&goal("selection-2", 0.5, 0.0, 0.05), 10.5);
        assert_eq!(busy[0].status, GoalState::Aborted);
        assert!(busy[0].message.contains("busy with selection-1"));
        assert!(arm.tick(10.6).is_empty());
        let done = arm.tick(30.0);
        assert_eq!((done[0].goal_id.as_str(), done[0].status), ("selection-1", GoalState::Succeeded));
        assert!(!arm.busy() && arm.gate().completed == 1);
    }

    #[test]
    fn unreachable_wrong_frame_unknown_task_and_bad_poses_are_aborted() {
        let mut arm = SimArm::new(ArmConfig { contract: Contract { tasks: ["drink".to_string()].into(), ..Contract::default() }, ..ArmConfig::default() });
        let far = goal("g", 1.5, 0.0, 0.0);
        let mut wrong_frame = goal("g", 0.5, 0.0, 0.0);
        wrong_frame.frame_id = "camera".into();
        let mut task = goal("g", 0.5, 0.0, 0.0);
        task.task = "juggle".into();
        let mut nan = goal("g", f64::NAN, 0.0, 0.0);
        nan.target.orientation.w = 1.0;
        let mut second = goal("g", 0.5, 0.0, 0.0);
        second.secondary_target = Some(far.target);
        for (g, why) in
            [(far, "reach"), (goal("g", 0.0, 0.0, 0.25), "body"), (goal("g", 0.5, 0.0, -0.3), "below"), (wrong_frame, "frame"), (task, "juggle"), (nan, "non-finite"), (second, "second target")]
        {
            let s = arm.on_goal(&g, 0.0);
            assert_eq!(s.len(), 1);
            assert_eq!(s[0].status, GoalState::Aborted);
            assert!(s[0].message.contains(why), "{why}: {}", s[0].message);
        }
        assert!(!arm.busy());
    }

    #[test]
    fn cancel_stops_the_running_goal_only() {
        let mut arm = SimArm::new(ArmConfig::default());
        arm.on_goal(&goal("selection-4", 0.5, 0.1, 0.05), 0.0);
        let other = arm.on_cancel(&GoalCancel { goal_id: "selection-3".into(), reason: "stop".into(), timestamp: 0.1 }, 0.1);
        assert_eq!(other[0].message, "not running");
        assert!(arm.busy());
        let c = arm.on_cancel(&GoalCancel { goal_id: "selection-4".into(), reason: "stop pictogram".into(), timestamp: 0.2 }, 0.2);
        assert_eq!(c[0].status, GoalState::Canceled);
        assert!(!arm.busy() && arm.tick(100.0).is_empty());
        // The goal cancelled before it arrived is never run.
        let late = arm.on_goal(&goal("selection-3", 0.5, 0.1, 0.05), 101.0);
        assert_eq!((late[0].status, late[0].message.as_str()), (GoalState::Aborted, "cancelled before it arrived"));
        assert!(!arm.busy());
    }

    #[test]
    fn a_goal_past_its_deadline_or_without_one_is_refused_and_never_runs() {
        let mut arm = SimArm::new(ArmConfig::default());
        for (deadline, now) in [(10.0, 10.5), (0.0, 1.0), (f64::NAN, 1.0), (f64::INFINITY, 1.0)] {
            let g = TaskGoal { deadline_host: deadline, ..goal("selection-7", 0.5, 0.1, 0.05) };
            let s = arm.on_goal(&g, now);
            assert_eq!(s.len(), 1, "deadline {deadline}");
            assert_eq!(s[0].status, GoalState::Aborted);
            assert!(s[0].message.contains("expired"), "{}", s[0].message);
            assert!(!arm.busy());
        }
        // Just in time: it runs.
        let g = TaskGoal { deadline_host: 10.0, ..goal("selection-8", 0.5, 0.1, 0.05) };
        assert_eq!(arm.on_goal(&g, 10.0)[0].status, GoalState::Accepted);
    }

    #[test]
    fn cancel_all_stops_whatever_runs_and_answers_when_nothing_does() {
        let mut arm = SimArm::new(ArmConfig::default());
        let all = GoalCancel { goal_id: CANCEL_ALL.into(), reason: "stop, state unknown".into(), timestamp: 0.0 };
        let idle = arm.on_cancel(&all, 0.0);
        assert_eq!((idle[0].goal_id.as_str(), idle[0].status), (CANCEL_ALL, GoalState::Canceled));
        arm.on_goal(&goal("selection-9", 0.5, 0.1, 0.05), 1.0);
        let c = arm.on_cancel(&all, 1.1);
        assert_eq!((c[0].goal_id.as_str(), c[0].status), ("selection-9", GoalState::Canceled));
        assert!(!arm.busy());
        // The cancel-all id is not remembered as a goal to refuse later.
        assert_eq!(arm.on_goal(&goal("selection-10", 0.5, 0.1, 0.05), 2.0)[0].status, GoalState::Accepted);
    }

    #[test]
    fn a_running_goal_halts_when_its_heartbeat_stops_and_runs_while_it_beats() {
        let mut arm = SimArm::new(ArmConfig::default());
        arm.on_goal(&goal("selection-13", 0.5, 0.1, 0.05), 0.0);
        let beat = |id: &str, t: f64| Heartbeat { goal_id: id.into(), timestamp: t };
        // Beats every 0.1 s (one for another goal among them) keep it going.
        for k in 1..=20 {
            let t = k as f64 * 0.1;
            arm.on_heartbeat(&beat("selection-13", t), t);
            assert!(arm.tick(t + 0.05).is_empty(), "halted at {t}");
        }
        arm.on_heartbeat(&beat("selection-99", 2.2), 2.2);
        // The last beat for it was at 2.0 s: halted by 2.35 s, not before.
        assert!(arm.tick(2.3).is_empty());
        let s = arm.tick(2.40);
        assert_eq!((s[0].goal_id.as_str(), s[0].status), ("selection-13", GoalState::Aborted));
        assert!(s[0].message.starts_with("halted: no heartbeat"), "{}", s[0].message);
        assert!(!arm.busy() && !arm.state(2.4).moving && arm.gate().halted == 1);
        assert!((arm.gate().heartbeat_gap_max_s - 0.1).abs() < 1e-9);
        // A goal whose supervisor never beats halts just after it starts.
        arm.on_goal(&goal("selection-14", 0.5, 0.1, 0.05), 3.0);
        assert!(arm.tick(3.3).is_empty());
        assert_eq!(arm.tick(3.4)[0].status, GoalState::Aborted);
        // The cancel-all id beats for whatever runs.
        arm.on_goal(&goal("selection-15", 0.5, 0.1, 0.05), 4.0);
        arm.on_heartbeat(&beat(CANCEL_ALL, 4.3), 4.3);
        assert!(arm.tick(4.6).is_empty());
    }

    #[test]
    fn an_arm_without_a_supervisor_runs_goals_to_the_end() {
        let mut arm = SimArm::new(ArmConfig { contract: Contract { heartbeat_timeout_s: None, ..Contract::default() }, ..ArmConfig::default() });
        arm.on_goal(&goal("selection-16", 0.5, 0.1, 0.05), 0.0);
        assert!(arm.tick(1.0).is_empty());
        assert_eq!(arm.tick(100.0)[0].status, GoalState::Succeeded);
    }

    #[test]
    fn a_target_outside_the_workspace_is_refused_even_within_reach() {
        let cfg = ArmConfig { contract: Contract { workspace: crate::workspace::Workspace::parse("0.3,1.0,-0.3,0.3,-0.05,0.4").unwrap(), ..Contract::default() }, ..ArmConfig::default() };
        let mut arm = SimArm::new(cfg);
        // 0.2 m in front of the base: within the arm's reach, not the table's.
        let s = arm.on_goal(&goal("selection-11", 0.2, 0.0, 0.3), 1.0);
        assert_eq!(s[0].status, GoalState::Aborted);
        assert!(s[0].message.contains("out of reach") && s[0].message.contains("workspace"), "{}", s[0].message);
        assert_eq!(arm.on_goal(&goal("selection-12", 0.5, 0.1, 0.05), 1.0)[0].status, GoalState::Accepted);
    }
}
