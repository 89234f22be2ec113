//! The reference robot: a simulated arm that takes task goals the way a
//! real arm node must (see docs/robot-interface.md). It checks each goal
//! (frame, known task, finite target inside its reach), runs one goal at a
//! time, reports accepted → executing → succeeded, or aborted with the
//! reason, and honours cancels. Pure: the caller passes the clock.
//!
//! Dead-man rule: a running goal needs the gaze cursor's [`Heartbeat`]
//! (the user's stop path is alive); none for `heartbeat_timeout_s` halts
//! it, reported as aborted. Call [`SimArm::tick`] at least every 50 ms so
//! the halt comes within 0.5 s of the last heartbeat.

use std::collections::BTreeSet;

use crate::localizer::{Iso, iso_of_pose, pose_of_iso};
use crate::schema::{ArmState, CANCEL_ALL, GoalCancel, GoalState, GoalStatus, Heartbeat, Pose, TaskGoal};

/// The heartbeat timeout arm nodes use unless told otherwise
/// (`ARM_HEARTBEAT_TIMEOUT_S`): three missed beats of the gaze cursor's
/// 0.1 s tick, plus one arm tick of 50 ms, stays under the 0.5 s bound.
pub const DEFAULT_HEARTBEAT_TIMEOUT_S: f64 = 0.35;

#[derive(Debug, Clone, PartialEq)]
pub struct ArmConfig {
    pub frame_id: String,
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
    /// Tasks this arm can do (empty: any).
    pub tasks: BTreeSet<String>,
    /// End effector → base while holding the camera for the user.
    pub home: Iso,
    /// Targets outside it are refused (`EYERAC_WORKSPACE_M`, the
    /// localizer's setting too).
    pub workspace: crate::workspace::Workspace,
    /// A running goal that hears no heartbeat for this long is halted;
    /// None: no supervisor (a test rig that drives the arm directly).
    pub heartbeat_timeout_s: Option<f64>,
}

impl Default for ArmConfig {
    fn default() -> Self {
        Self {
            frame_id: "base".into(),
            max_reach_m: 0.902,
            min_reach_m: 0.12,
            shoulder_z_m: 0.24,
            min_z_m: -0.02,
            speed_m_s: 0.2,
            task_s: 2.0,
            tasks: BTreeSet::new(),
            home: Iso::identity(),
            workspace: crate::workspace::Workspace::default(),
            heartbeat_timeout_s: Some(DEFAULT_HEARTBEAT_TIMEOUT_S),
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
struct Running {
    goal_id: String,
    done_at: f64,
    /// The last heartbeat for it (its start counts as one: the gaze cursor
    /// beats from the selection on, before the goal arrives).
    heartbeat_at: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct SimArm {
    cfg: ArmConfig,
    running: Option<Running>,
    /// Goals cancelled before they arrived (a cancel can overtake its goal):
    /// never run when they do.
    cancelled_early: std::collections::VecDeque<String>,
    pub completed: u64,
    pub aborted: u64,
    /// Goals halted by the dead-man rule.
    pub halted: u64,
    /// Longest wait between two heartbeats of a running goal, seconds (how
    /// close the dataflow came to a halt).
    pub heartbeat_gap_max_s: f64,
}

fn status(goal_id: &str, s: GoalState, message: impl Into<String>, now: f64) -> GoalStatus {
    GoalStatus { goal_id: goal_id.into(), status: s, message: message.into(), timestamp: now }
}

impl SimArm {
    pub fn new(cfg: ArmConfig) -> Self {
        Self { cfg, running: None, cancelled_early: Default::default(), completed: 0, aborted: 0, halted: 0, heartbeat_gap_max_s: 0.0 }
    }

    /// Why the arm cannot reach `p` (None: it can).
    fn unreachable(&self, what: &str, p: &Pose) -> Option<String> {
        let iso = match iso_of_pose(p) {
            Ok(i) => i,
            Err(e) => return Some(format!("{what}: {e}")),
        };
        let t = iso.translation.vector;
        let r = (t - nalgebra::Vector3::new(0.0, 0.0, self.cfg.shoulder_z_m)).norm();
        if r > self.cfg.max_reach_m {
            return Some(format!("{what} is {r:.2} m from the shoulder, beyond the {:.2} m reach", self.cfg.max_reach_m));
        }
        if r < self.cfg.min_reach_m {
            return Some(format!("{what} is {r:.2} m from the shoulder, inside the arm's own body"));
        }
        if t.z < self.cfg.min_z_m {
            return Some(format!("{what} is {:.2} m below the base", -t.z));
        }
        self.cfg.workspace.outside([t.x, t.y, t.z]).map(|why| format!("{what}: {why}"))
    }

    pub fn on_goal(&mut self, g: &TaskGoal, now: f64) -> Vec<GoalStatus> {
        let reject = |arm: &mut Self, why: String| {
            arm.aborted += 1;
            vec![status(&g.goal_id, GoalState::Aborted, why, now)]
        };
        if self.cancelled_early.contains(&g.goal_id) {
            return reject(self, "cancelled before it arrived".into());
        }
        if !(g.deadline_host.is_finite() && now <= g.deadline_host) {
            // The user was told by then that this selection is over.
            return reject(self, format!("expired: deadline passed {:.2} s ago", now - g.deadline_host));
        }
        if let Some(r) = &self.running {
            return reject(self, format!("busy with {}", r.goal_id));
        }
        if g.frame_id != self.cfg.frame_id {
            return reject(self, format!("goal in frame {:?}, the arm works in {:?}", g.frame_id, self.cfg.frame_id));
        }
        if !self.cfg.tasks.is_empty() && !self.cfg.tasks.contains(&g.task) {
            return reject(self, format!("task {:?} is not one this arm does", g.task));
        }
        let mut checks = vec![("target", g.target)];
        checks.extend(g.secondary_target.map(|s| ("second target", s)));
        if let Some(why) = checks.iter().find_map(|(what, p)| self.unreachable(what, p)) {
            return reject(self, why);
        }
        // Out and back along straight lines, plus the task itself.
        let home = self.cfg.home.translation.vector;
        let mut path = 0.0;
        let mut at = home;
        for (_, p) in &checks {
            let t = nalgebra::Vector3::new(p.position.x, p.position.y, p.position.z);
            path += (t - at).norm();
            at = t;
        }
        path += (home - at).norm();
        let done_at = now + path / self.cfg.speed_m_s + self.cfg.task_s;
        self.running = Some(Running { goal_id: g.goal_id.clone(), done_at, heartbeat_at: now });
        vec![
            status(&g.goal_id, GoalState::Accepted, format!("{} at [{:.3}, {:.3}, {:.3}]", g.task, g.target.position.x, g.target.position.y, g.target.position.z), now),
            status(&g.goal_id, GoalState::Executing, format!("{:.1} s", done_at - now), now),
        ]
    }

    pub fn on_cancel(&mut self, c: &GoalCancel, now: f64) -> Vec<GoalStatus> {
        match &self.running {
            // The running goal by its id, or by the cancel-all id (a stop
            // from a supervisor that does not know what runs).
            Some(r) if r.goal_id == c.goal_id || c.goal_id == CANCEL_ALL => {
                let id = r.goal_id.clone();
                self.running = None;
                vec![status(&id, GoalState::Canceled, format!("cancelled: {}", c.reason), now)]
            }
            _ if c.goal_id == CANCEL_ALL => vec![status(CANCEL_ALL, GoalState::Canceled, "nothing running", now)],
            // Nothing of that id runs: say so (the sender may be waiting),
            // and refuse it should it arrive later.
            _ => {
                self.cancelled_early.push_back(c.goal_id.clone());
                if self.cancelled_early.len() > 64 {
                    self.cancelled_early.pop_front();
                }
                vec![status(&c.goal_id, GoalState::Canceled, "not running", now)]
            }
        }
    }

    /// A heartbeat for the running goal (or for any, [`CANCEL_ALL`]) keeps
    /// it going; one for another goal keeps nothing alive.
    pub fn on_heartbeat(&mut self, h: &Heartbeat, now: f64) {
        if let Some(r) = &mut self.running
            && (h.goal_id == r.goal_id || h.goal_id == CANCEL_ALL)
        {
            self.heartbeat_gap_max_s = self.heartbeat_gap_max_s.max(now - r.heartbeat_at);
            r.heartbeat_at = r.heartbeat_at.max(now);
        }
    }

    pub fn tick(&mut self, now: f64) -> Vec<GoalStatus> {
        match &self.running {
            Some(r) if self.cfg.heartbeat_timeout_s.is_some_and(|limit| now - r.heartbeat_at > limit) => {
                let (id, silent) = (r.goal_id.clone(), now - r.heartbeat_at);
                self.running = None;
                self.halted += 1;
                self.aborted += 1;
                let why = format!("halted: no heartbeat for {silent:.2} s (the user's stop path is lost)");
                vec![status(&id, GoalState::Aborted, why, now)]
            }
            Some(r) if now >= r.done_at => {
                let id = r.goal_id.clone();
                self.running = None;
                self.completed += 1;
                vec![status(&id, GoalState::Succeeded, "done", now)]
            }
            _ => Vec::new(),
        }
    }

    pub fn busy(&self) -> bool {
        self.running.is_some()
    }

    /// The simulated arm holds the camera at its home pose throughout: the
    /// simulated robot camera's view is still.
    pub fn state(&self, now: f64) -> ArmState {
        let goal_id = self.running.as_ref().map_or_else(String::new, |r| r.goal_id.clone());
        ArmState { frame_id: self.cfg.frame_id.clone(), ee_pose: pose_of_iso(&self.cfg.home), moving: self.busy(), goal_id, timestamp: now }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::schema::{Quaternion, Vector3};

    fn goal(id: &str, x: f64, y: f64, z: f64) -> TaskGoal {
        TaskGoal {
            goal_id: id.into(),
            task: "drink".into(),
            frame_id: "base".into(),
            target: Pose { position: Vector3 { x, y, z }, orientation: Quaternion::default() },
            deadline_host: 1e6,
            ..Default::default()
        }
    }

    #[test]
    fn a_reachable_goal_runs_to_success_and_one_at_a_time() {
        // No supervisor: the heartbeat has its own test.
        let mut arm = SimArm::new(ArmConfig { heartbeat_timeout_s: None, ..ArmConfig::default() });
        let s = arm.on_goal(&goal("selection-1", 0.5, 0.1, 0.05), 10.0);
        assert_eq!(s.iter().map(|s| s.status).collect::<Vec<_>>(), [GoalState::Accepted, GoalState::Executing]);
        assert!(arm.state(10.0).moving);
        let busy = arm.on_goal(&goal("selection-2", 0.5, 0.0, 0.05), 10.5);
        assert_eq!(busy[0].status, GoalState::Aborted);
        assert!(busy[0].message.contains("busy with selection-1"));
        assert!(arm.tick(10.6).is_empty());
        let done = arm.tick(30.0);
        assert_eq!((done[0].goal_id.as_str(), done[0].status), ("selection-1", GoalState::Succeeded));
        assert!(!arm.busy() && arm.completed == 1);
    }

    #[test]
    fn unreachable_wrong_frame_unknown_task_and_bad_poses_are_aborted() {
        let mut arm = SimArm::new(ArmConfig { tasks: ["drink".to_string()].into(), ..ArmConfig::default() });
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
        assert!(!arm.busy() && !arm.state(2.4).moving && arm.halted == 1);
        assert!((arm.heartbeat_gap_max_s - 0.1).abs() < 1e-9);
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
        let mut arm = SimArm::new(ArmConfig { heartbeat_timeout_s: None, ..ArmConfig::default() });
        arm.on_goal(&goal("selection-16", 0.5, 0.1, 0.05), 0.0);
        assert!(arm.tick(1.0).is_empty());
        assert_eq!(arm.tick(100.0)[0].status, GoalState::Succeeded);
    }

    #[test]
    fn a_target_outside_the_workspace_is_refused_even_within_reach() {
        let cfg = ArmConfig { workspace: crate::workspace::Workspace::parse("0.3,1.0,-0.3,0.3,-0.05,0.4").unwrap(), ..ArmConfig::default() };
        let mut arm = SimArm::new(cfg);
        // 0.2 m in front of the base: within the arm's reach, not the table's.
        let s = arm.on_goal(&goal("selection-11", 0.2, 0.0, 0.3), 1.0);
        assert_eq!(s[0].status, GoalState::Aborted);
        assert!(s[0].message.contains("out of reach") && s[0].message.contains("workspace"), "{}", s[0].message);
        assert_eq!(arm.on_goal(&goal("selection-12", 0.5, 0.1, 0.05), 1.0)[0].status, GoalState::Accepted);
    }
}
