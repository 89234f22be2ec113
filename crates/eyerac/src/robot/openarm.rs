//! The arm adapter for dora-hub's OpenArm stack (`dora-openarm-ik` →
//! `dora-openarm-mujoco` → `dora-openarm-fk`, or a real OpenArm's driver in
//! the simulator's place). It keeps the contract of docs/robot-interface.md
//! ([`GoalGate`]) and turns a goal into what the stack understands: a pose
//! target for the right hand in the model's `arm_origin` frame, resent
//! every tick (the IK node moves one bounded step per target and never
//! says it failed), until forward kinematics puts the hand within
//! `tolerance_m` of the goal's target — or a timeout fails the goal.
//! Stopping is not sending: the IK node commands nothing without a target,
//! so a cancel, a halt or a failure stops the hand where it is; the
//! adapter then watches forward kinematics until the hand is still and
//! records how long that took.
//!
//! Frames: `base` is the robot base frame of the rest of the system (x
//! forward, y left, z up); `arm` is OpenArm's `arm_origin` (same axes in
//! the v2 model), placed by `base_from_arm` (`OPENARM_BASE_FROM_ARM`).

use nalgebra::{Point3, Quaternion as NaQuaternion, UnitQuaternion, Vector3};

use super::{Contract, GoalGate, Stopped, status, targets};
use crate::localizer::pose_of_iso;
use crate::schema::{ArmState, GoalCancel, GoalState, GoalStatus, Heartbeat, SchemaError, TaskGoal};
use crate::transforms::Iso;

#[path = "openarm_component.rs"]
mod component;
#[path = "openarm_settings.rs"]
mod settings;
#[path = "openarm_wire.rs"]
mod wire;
use wire::hand_pose_invalid;
pub use wire::{pose_from_arrow, pose_to_arrow};

/// OpenArm v2's right shoulder (joint 2's axis) in `arm_origin`, metres:
/// reach is measured from here.
pub const RIGHT_SHOULDER_IN_ARM_M: [f64; 3] = [0.0, -0.154, 0.0];

/// The ready pose's hand position: 0.25 m in front of the right shoulder,
/// 0.15 m below it.
pub const READY_IN_ARM_M: [f64; 3] = [0.25, -0.154, -0.15];

/// The ready pose's name among a goal's waypoints (the others are the
/// goal's own targets, named as [`targets`] names them).
pub const READY_POSE: &str = "ready pose";

#[derive(Debug, Clone, PartialEq)]
pub struct OpenArmConfig {
    pub contract: Contract,
    /// `arm_origin` → base (`OPENARM_BASE_FROM_ARM`): where the arm stands
    /// by the table.
    pub base_from_arm: Iso,
    pub shoulder_in_arm_m: [f64; 3],
    /// Each goal first brings the hand here (arm frame), out in front of
    /// the shoulder: from a known pose the IK's steps find targets it
    /// misses from some others (a local minimum it never leaves).
    pub ready_in_arm_m: Option<[f64; 3]>,
    /// Targets farther from the shoulder are refused (the right arm
    /// reaches about 0.44 m; the margin keeps IK off the singular edge).
    pub max_reach_m: f64,
    /// Nearer ones would fold the arm into itself.
    pub min_reach_m: f64,
    /// Targets below this height (base frame) are under the table.
    pub min_z_m: f64,
    /// The hand within this of a target has reached it.
    pub tolerance_m: f64,
    /// A goal not reached by then fails (aborted) and the arm stops.
    pub goal_timeout_s: f64,
    /// Without a forward-kinematics pose for this long the arm is driven
    /// blind: the goal fails and targets stop.
    pub hand_pose_timeout_s: f64,
    /// A hand slower than this is still.
    pub still_m_s: f64,
    /// The hand's speed along its path: the target the IK node gets moves
    /// toward the waypoint at this speed (the IK node's own limit is
    /// 0.6–0.9 m/s, too fast beside a user).
    pub max_speed_m_s: f64,
    /// Once at the target, the task itself (grasp, bring, pour: the task
    /// operators' part) takes this long; the hand holds meanwhile and the
    /// goal still runs (cancel and the heartbeat still stop it).
    pub task_s: f64,
}

impl Default for OpenArmConfig {
    fn default() -> Self {
        Self {
            contract: Contract::default(),
            base_from_arm: Iso::identity(),
            shoulder_in_arm_m: RIGHT_SHOULDER_IN_ARM_M,
            ready_in_arm_m: Some(READY_IN_ARM_M),
            max_reach_m: 0.42,
            min_reach_m: 0.10,
            min_z_m: -0.02,
            tolerance_m: 0.01,
            goal_timeout_s: 20.0,
            hand_pose_timeout_s: 0.5,
            still_m_s: 0.01,
            max_speed_m_s: 0.2,
            task_s: 2.0,
        }
    }
}

impl OpenArmConfig {
    fn shoulder(&self) -> Point3<f64> {
        Point3::from(self.shoulder_in_arm_m)
    }

    /// Why the arm cannot reach `base_from_target`, or None.
    pub fn unreachable(&self, base_from_target: &Iso) -> Option<String> {
        let p_base = base_from_target.translation.vector;
        let p_arm = self.base_from_arm.inverse() * Point3::from(p_base);
        let r = (p_arm - self.shoulder()).norm();
        if r > self.max_reach_m {
            return Some(format!("unreachable: {r:.2} m from the shoulder, beyond the arm's {:.2} m reach", self.max_reach_m));
        }
        if r < self.min_reach_m {
            return Some(format!("unreachable: {r:.2} m from the shoulder, inside the arm's own body"));
        }
        (p_base.z < self.min_z_m).then(|| format!("unreachable: {:.2} m below the base", -p_base.z))
    }

    /// The IK node's target for a point (base frame): position in the arm
    /// frame, the hand pointing down and turned toward it from the
    /// shoulder (a reachable, repeatable orientation), gripper open.
    pub fn pose_target(&self, p_base: Point3<f64>) -> [f32; 8] {
        let p = self.base_from_arm.inverse() * p_base;
        let d = p - self.shoulder();
        let q = UnitQuaternion::from_euler_angles(0.0, 0.0, d.y.atan2(d.x));
        [p.x, p.y, p.z, q.w, q.i, q.j, q.k, 0.0].map(|v| v as f32)
    }

    /// Where a goal takes the hand, in order (base frame): the ready pose,
    /// then the goal's targets (labelled as [`targets`] does).
    pub fn waypoints(&self, g: &TaskGoal) -> Vec<(&'static str, Point3<f64>)> {
        let ready = self.ready_in_arm_m.map(|r| (READY_POSE, self.base_from_arm * Point3::from(r)));
        ready.into_iter().chain(targets(g).into_iter().map(|(what, p)| (what, Point3::new(p.position.x, p.position.y, p.position.z)))).collect()
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct HandSample {
    base_from_hand: Iso,
    at: f64,
    /// Since the sample before, m/s (None for the first).
    speed_m_s: Option<f64>,
}

/// A stop that forward kinematics has not yet shown still.
#[derive(Debug, Clone, PartialEq)]
struct PendingStop {
    since: f64,
    cancelled: bool,
}

/// A goal's target reached: where it was, where the hand ended.
#[derive(Debug, Clone, PartialEq)]
pub struct Reached {
    pub goal_id: String,
    pub target_base_m: [f64; 3],
    pub hand_base_m: [f64; 3],
    pub error_m: f64,
}

/// What a tick asks the node to send.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Tick {
    /// The IK node's target this tick (None: command nothing, the hand stays).
    pub target: Option<[f32; 8]>,
    pub statuses: Vec<GoalStatus>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct OpenArm {
    cfg: OpenArmConfig,
    gate: GoalGate,
    hand: Option<HandSample>,
    /// Which of the running goal's waypoints the hand is driven to.
    waypoint: usize,
    /// The point the IK node is sent to (base frame), moving toward the
    /// waypoint at `max_speed_m_s`, and when it last moved.
    carrot: Option<(Point3<f64>, f64)>,
    /// Every target reached: the task runs until then (the last error, m).
    task_until: Option<(f64, f64)>,
    stop: Option<PendingStop>,
    /// Seconds from each cancel message to a still hand.
    pub cancel_stops_s: Vec<f64>,
    /// Stops forward kinematics never showed still (it went silent).
    pub stops_unconfirmed: u64,
    pub reached: Vec<Reached>,
}

impl OpenArm {
    pub fn new(cfg: OpenArmConfig) -> Self {
        let gate = GoalGate::new(cfg.contract.clone());
        Self { cfg, gate, hand: None, waypoint: 0, carrot: None, task_until: None, stop: None, cancel_stops_s: Vec::new(), stops_unconfirmed: 0, reached: Vec::new() }
    }

    pub fn gate(&self) -> &GoalGate {
        &self.gate
    }

    pub fn on_goal(&mut self, g: &TaskGoal, now: f64) -> Vec<GoalStatus> {
        let cfg = &self.cfg;
        if let Err(refused) = self.gate.admit(g, now, |p| cfg.unreachable(p)) {
            return vec![refused];
        }
        if self.hand.is_none_or(|h| now - h.at > self.cfg.hand_pose_timeout_s) {
            // Never move an arm whose hand nobody sees.
            let stopped = self.gate.finish(GoalState::Aborted, "no hand pose from forward kinematics: the arm stack is not running", now);
            return stopped.into_iter().map(|s| s.status).collect();
        }
        self.waypoint = 0;
        self.task_until = None;
        self.carrot = self.hand.map(|h| (Point3::from(h.base_from_hand.translation.vector), now));
        let t = g.target.position;
        vec![
            status(&g.goal_id, GoalState::Accepted, format!("{} at [{:.3}, {:.3}, {:.3}]", g.task, t.x, t.y, t.z), now),
            status(&g.goal_id, GoalState::Executing, format!("reaching, {:.0} s at most", self.cfg.goal_timeout_s), now),
        ]
    }

    pub fn on_cancel(&mut self, c: &GoalCancel, now: f64) -> Vec<GoalStatus> {
        let (statuses, stopped) = self.gate.on_cancel(c, now);
        if stopped.is_some() {
            // From the cancel message itself (same host clock), not from
            // its arrival: the bound is on the user's stop.
            let sent = if c.timestamp.is_finite() && c.timestamp <= now { c.timestamp } else { now };
            self.begin_stop(sent, true);
        }
        statuses
    }

    pub fn on_heartbeat(&mut self, h: &Heartbeat, now: f64) {
        self.gate.on_heartbeat(h, now);
    }

    fn begin_stop(&mut self, since: f64, cancelled: bool) {
        if self.stop.take().is_some() {
            self.stops_unconfirmed += 1;
        }
        self.stop = Some(PendingStop { since, cancelled });
    }

    fn stopped(&mut self, s: Option<Stopped>, now: f64) -> Vec<GoalStatus> {
        s.map(|s| {
            self.begin_stop(now, false);
            s.status
        })
        .into_iter()
        .collect()
    }

    /// Forward kinematics' hand pose (`[px, py, pz, qw, qx, qy, qz,
    /// gripper]` in the arm frame) arrived.
    pub fn on_hand_pose(&mut self, pose: [f32; 8], now: f64) -> Result<Vec<GoalStatus>, SchemaError> {
        if !pose.iter().all(|v| v.is_finite()) {
            return Err(hand_pose_invalid("non-finite values".into()));
        }
        let [x, y, z, qw, qx, qy, qz, _] = pose.map(f64::from);
        let q = NaQuaternion::new(qw, qx, qy, qz);
        if q.norm() < 1e-6 {
            return Err(hand_pose_invalid("a zero quaternion".into()));
        }
        let arm_from_hand = Iso::from_parts(Vector3::new(x, y, z).into(), UnitQuaternion::from_quaternion(q));
        let base_from_hand = self.cfg.base_from_arm * arm_from_hand;
        let speed_m_s = self.hand.filter(|h| now > h.at).map(|h| (base_from_hand.translation.vector - h.base_from_hand.translation.vector).norm() / (now - h.at));
        let previous_at = self.hand.map(|h| h.at);
        self.hand = Some(HandSample { base_from_hand, at: now, speed_m_s });
        // Still over an interval wholly after the stop: stopped.
        if let (Some(stop), Some(v), Some(prev)) = (&self.stop, speed_m_s, previous_at)
            && prev >= stop.since
            && v < self.cfg.still_m_s
        {
            if stop.cancelled {
                self.cancel_stops_s.push(now - stop.since);
            }
            self.stop = None;
        }
        Ok(self.check_reached(now))
    }

    fn check_reached(&mut self, now: f64) -> Vec<GoalStatus> {
        let (Some(r), Some(h)) = (self.gate.running(), self.hand) else { return Vec::new() };
        let goal = r.goal.clone();
        let all = self.cfg.waypoints(&goal);
        let Some((what, target)) = all.get(self.waypoint).copied() else { return Vec::new() };
        let hand = Point3::from(h.base_from_hand.translation.vector);
        let error_m = (hand - target).norm();
        if error_m > self.cfg.tolerance_m {
            return Vec::new();
        }
        if what != READY_POSE {
            self.reached.push(Reached { goal_id: goal.goal_id.clone(), target_base_m: target.coords.into(), hand_base_m: hand.coords.into(), error_m });
        }
        self.waypoint += 1;
        if self.waypoint == all.len() {
            self.task_until = Some((now + self.cfg.task_s, error_m));
            return self.task_done(now);
        }
        Vec::new()
    }

    fn task_done(&mut self, now: f64) -> Vec<GoalStatus> {
        let Some((_, error_m)) = self.task_until.filter(|(until, _)| now >= *until) else { return Vec::new() };
        self.task_until = None;
        let done = self.gate.finish(GoalState::Succeeded, format!("reached: hand {:.1} cm from the target", error_m * 100.0), now);
        done.into_iter().map(|s| s.status).collect()
    }

    pub fn tick(&mut self, now: f64) -> Tick {
        if let Some(halt) = self.gate.halt_if_silent(now) {
            return Tick { target: None, statuses: self.stopped(Some(halt), now) };
        }
        if let Some(stop) = &self.stop
            && self.hand.is_none_or(|h| now - h.at > self.cfg.hand_pose_timeout_s)
            && now - stop.since > self.cfg.hand_pose_timeout_s
        {
            // Forward kinematics went silent: nobody can say it stopped.
            self.stop = None;
            self.stops_unconfirmed += 1;
        }
        if self.gate.running().is_some() && self.task_until.is_some() {
            // At the target, the task running: nothing to command.
            return Tick { target: None, statuses: self.task_done(now) };
        }
        let Some(r) = self.gate.running() else { return Tick::default() };
        let goal = r.goal.clone();
        let started_at = r.started_at;
        let hand = self.hand;
        if let Some(silent) = hand.map(|h| now - h.at).filter(|s| *s > self.cfg.hand_pose_timeout_s) {
            let stopped = self.gate.finish(GoalState::Aborted, format!("stopped: no hand pose from forward kinematics for {silent:.2} s"), now);
            return Tick { target: None, statuses: self.stopped(stopped, now) };
        }
        let waypoints = self.cfg.waypoints(&goal);
        let Some((what, target)) = waypoints.get(self.waypoint).copied() else { return Tick::default() };
        if now - started_at > self.cfg.goal_timeout_s {
            let off = hand.map_or(f64::NAN, |h| (Point3::from(h.base_from_hand.translation.vector) - target).norm());
            let why = format!("not reached: hand {:.1} cm from the {what} after {:.0} s", off * 100.0, self.cfg.goal_timeout_s);
            let stopped = self.gate.finish(GoalState::Aborted, why, now);
            return Tick { target: None, statuses: self.stopped(stopped, now) };
        }
        // The carrot moves at most max_speed · dt (dt capped: a late tick
        // is no licence to jump).
        let (carrot, at) = self.carrot.unwrap_or((target, now));
        let step_m = self.cfg.max_speed_m_s * (now - at).clamp(0.0, 0.1);
        let to_go = target - carrot;
        let carrot = if to_go.norm() <= step_m { target } else { carrot + to_go * (step_m / to_go.norm()) };
        self.carrot = Some((carrot, now));
        Tick { target: Some(self.cfg.pose_target(carrot)), statuses: Vec::new() }
    }

    /// The arm's state, once forward kinematics has shown the hand.
    pub fn state(&self, now: f64) -> Option<ArmState> {
        let h = self.hand?;
        let moving = self.gate.running().is_some() || h.speed_m_s.is_some_and(|v| v >= self.cfg.still_m_s);
        Some(ArmState { frame_id: self.cfg.contract.frame_id.clone(), ee_pose: pose_of_iso(&h.base_from_hand), moving, goal_id: self.gate.goal_id(), timestamp: now })
    }
}

impl super::Arm for OpenArm {
    fn on_goal(&mut self, g: &TaskGoal, now: f64) -> Vec<GoalStatus> {
        OpenArm::on_goal(self, g, now)
    }
    fn on_cancel(&mut self, c: &GoalCancel, now: f64) -> Vec<GoalStatus> {
        OpenArm::on_cancel(self, c, now)
    }
    fn on_heartbeat(&mut self, h: &Heartbeat, now: f64) {
        OpenArm::on_heartbeat(self, h, now)
    }
}

#[cfg(test)]
#[path = "openarm_tests.rs"]
mod tests;
