//! Arm nodes: what every arm keeps of the contract in
//! docs/robot-interface.md ([`GoalGate`]: the checks before a goal may
//! move anything, one goal at a time, cancels that may overtake their
//! goal, the dead-man heartbeat), and the arms built on it:
//! [`sim::SimArm`], the reference arm that only keeps time, and
//! [`openarm::OpenArm`], the adapter that drives dora-hub's OpenArm
//! IK → MuJoCo → FK stack. Pure: the caller passes the clock.

pub mod openarm;
pub mod sim;

use std::collections::{BTreeSet, VecDeque};

use crate::localizer::iso_of_pose;
use crate::schema::{CANCEL_ALL, GoalCancel, GoalState, GoalStatus, Heartbeat, Pose, TaskGoal};
use crate::transforms::Iso;

pub use sim::{ArmConfig, SimArm};

/// The heartbeat timeout arm nodes use unless told otherwise
/// (`ARM_HEARTBEAT_TIMEOUT_S`): three missed beats of the gaze cursor's
/// 0.1 s tick, plus one arm tick of 50 ms, stays under the 0.5 s bound.
pub const DEFAULT_HEARTBEAT_TIMEOUT_S: f64 = 0.35;

/// The settings every arm shares with the rest of the system.
#[derive(Debug, Clone, PartialEq)]
pub struct Contract {
    pub frame_id: String,
    /// Tasks this arm can do (empty: any).
    pub tasks: BTreeSet<String>,
    /// Targets outside it are refused (`EYERAC_WORKSPACE_M`, the
    /// localizer's setting too).
    pub workspace: crate::workspace::Workspace,
    /// A running goal that hears no heartbeat for this long is halted;
    /// None: no supervisor (a test rig that drives the arm directly).
    pub heartbeat_timeout_s: Option<f64>,
}

impl Default for Contract {
    fn default() -> Self {
        Self { frame_id: "base".into(), tasks: BTreeSet::new(), workspace: crate::workspace::Workspace::default(), heartbeat_timeout_s: Some(DEFAULT_HEARTBEAT_TIMEOUT_S) }
    }
}

impl Contract {
    /// The settings every arm reads: `EYERAC_WORKSPACE_M`,
    /// `ARM_HEARTBEAT_TIMEOUT_S`.
    pub fn read(s: &crate::settings::Settings) -> Result<Self, crate::settings::SettingError> {
        let heartbeat_s =
            s.number("ARM_HEARTBEAT_TIMEOUT_S", DEFAULT_HEARTBEAT_TIMEOUT_S, "the dead-man rule: a running goal without the gaze cursor's heartbeat this long halts (0: off, test rigs only)")?;
        Ok(Self { workspace: crate::workspace::Workspace::read(s)?, heartbeat_timeout_s: Self::heartbeat_from_seconds(heartbeat_s)?, ..Self::default() })
    }

    /// `ARM_HEARTBEAT_TIMEOUT_S` as seconds (0: no supervisor).
    pub fn heartbeat_from_seconds(s: f64) -> Result<Option<f64>, crate::settings::SettingError> {
        if s.is_finite() && s >= 0.0 { Ok((s > 0.0).then_some(s)) } else { Err(crate::settings::SettingError::new("ARM_HEARTBEAT_TIMEOUT_S", s, "0 (off) or a positive number of seconds")) }
    }
}

pub fn status(goal_id: &str, s: GoalState, message: impl Into<String>, now: f64) -> GoalStatus {
    GoalStatus { goal_id: goal_id.into(), status: s, message: message.into(), timestamp: now }
}

/// The goal an arm runs.
#[derive(Debug, Clone, PartialEq)]
pub struct Running {
    pub goal: TaskGoal,
    pub started_at: f64,
    /// The last heartbeat for it (its start counts as one: the gaze cursor
    /// beats from the selection on, before the goal arrives).
    heartbeat_at: f64,
}

/// What ended a running goal from outside the arm's own motion.
#[derive(Debug, Clone, PartialEq)]
pub struct Stopped {
    pub goal_id: String,
    pub status: GoalStatus,
}

/// The contract's state machine, without the motion: which goal runs,
/// which are refused, and when a running one must stop.
#[derive(Debug, Clone, PartialEq)]
pub struct GoalGate {
    pub contract: Contract,
    running: Option<Running>,
    /// Goals cancelled before they arrived (a cancel can overtake its goal):
    /// never run when they do.
    cancelled_early: VecDeque<String>,
    pub completed: u64,
    pub aborted: u64,
    /// Goals halted by the dead-man rule.
    pub halted: u64,
    /// Longest wait between two heartbeats of a running goal, seconds (how
    /// close the dataflow came to a halt).
    pub heartbeat_gap_max_s: f64,
}

impl GoalGate {
    pub fn new(contract: Contract) -> Self {
        Self { contract, running: None, cancelled_early: VecDeque::new(), completed: 0, aborted: 0, halted: 0, heartbeat_gap_max_s: 0.0 }
    }

    pub fn running(&self) -> Option<&Running> {
        self.running.as_ref()
    }

    /// Takes `g` as the running goal when every check passes; otherwise the
    /// refusal to send (and nothing runs). `reach` says why the arm cannot
    /// reach a pose (base frame), or None; the workspace is checked here.
    pub fn admit(&mut self, g: &TaskGoal, now: f64, reach: impl Fn(&Iso) -> Option<String>) -> Result<(), GoalStatus> {
        let refusal = self.refusal(g, now, reach);
        match refusal {
            Some(why) => {
                self.aborted += 1;
                Err(status(&g.goal_id, GoalState::Aborted, why, now))
            }
            None => {
                self.running = Some(Running { goal: g.clone(), started_at: now, heartbeat_at: now });
                Ok(())
            }
        }
    }

    fn refusal(&self, g: &TaskGoal, now: f64, reach: impl Fn(&Iso) -> Option<String>) -> Option<String> {
        if self.cancelled_early.contains(&g.goal_id) {
            return Some("cancelled before it arrived".into());
        }
        if !(g.deadline_host.is_finite() && now <= g.deadline_host) {
            // The user was told by then that this selection is over.
            return Some(format!("expired: deadline passed {:.2} s ago", now - g.deadline_host));
        }
        if let Some(r) = &self.running {
            return Some(format!("busy with {}", r.goal.goal_id));
        }
        if g.frame_id != self.contract.frame_id {
            return Some(format!("goal in frame {:?}, the arm works in {:?}", g.frame_id, self.contract.frame_id));
        }
        if !self.contract.tasks.is_empty() && !self.contract.tasks.contains(&g.task) {
            return Some(format!("task {:?} is not one this arm does", g.task));
        }
        targets(g).into_iter().find_map(|(what, p)| {
            let iso = match iso_of_pose(&p) {
                Ok(i) => i,
                Err(e) => return Some(format!("{what}: {e}")),
            };
            let t = iso.translation.vector;
            reach(&iso).or_else(|| self.contract.workspace.outside([t.x, t.y, t.z])).map(|why| format!("{what}: {why}"))
        })
    }

    pub fn on_cancel(&mut self, c: &GoalCancel, now: f64) -> (Vec<GoalStatus>, Option<Stopped>) {
        match &self.running {
            // The running goal by its id, or by the cancel-all id (a stop
            // from a supervisor that does not know what runs).
            Some(r) if r.goal.goal_id == c.goal_id || c.goal_id == CANCEL_ALL => {
                let id = r.goal.goal_id.clone();
                self.running = None;
                let s = status(&id, GoalState::Canceled, format!("cancelled: {}", c.reason), now);
                (vec![s.clone()], Some(Stopped { goal_id: id, status: s }))
            }
            _ if c.goal_id == CANCEL_ALL => (vec![status(CANCEL_ALL, GoalState::Canceled, "nothing running", now)], None),
            // Nothing of that id runs: say so (the sender may be waiting),
            // and refuse it should it arrive later.
            _ => {
                self.cancelled_early.push_back(c.goal_id.clone());
                if self.cancelled_early.len() > 64 {
                    self.cancelled_early.pop_front();
                }
                (vec![status(&c.goal_id, GoalState::Canceled, "not running", now)], None)
            }
        }
    }

    /// A heartbeat for the running goal (or for any, [`CANCEL_ALL`]) keeps
    /// it going; one for another goal keeps nothing alive.
    pub fn on_heartbeat(&mut self, h: &Heartbeat, now: f64) {
        if let Some(r) = &mut self.running
            && (h.goal_id == r.goal.goal_id || h.goal_id == CANCEL_ALL)
        {
            self.heartbeat_gap_max_s = self.heartbeat_gap_max_s.max(now - r.heartbeat_at);
            r.heartbeat_at = r.heartbeat_at.max(now);
        }
    }

    /// The dead-man rule: the halt of a running goal whose heartbeat
    /// stopped, if it is due.
    pub fn halt_if_silent(&mut self, now: f64) -> Option<Stopped> {
        let r = self.running.as_ref()?;
        let limit = self.contract.heartbeat_timeout_s?;
        let silent = now - r.heartbeat_at;
        if silent <= limit {
            return None;
        }
        self.halted += 1;
        let why = format!("halted: no heartbeat for {silent:.2} s (the user's stop path is lost)");
        self.finish(GoalState::Aborted, why, now)
    }

    /// Ends the running goal with `state` (succeeded or aborted by the
    /// arm itself).
    pub fn finish(&mut self, state: GoalState, message: impl Into<String>, now: f64) -> Option<Stopped> {
        let r = self.running.take()?;
        match state {
            GoalState::Succeeded => self.completed += 1,
            _ => self.aborted += 1,
        }
        let s = status(&r.goal.goal_id, state, message, now);
        Some(Stopped { goal_id: r.goal.goal_id, status: s })
    }

    /// The running goal's id, empty when none (ArmState's `goal_id`).
    pub fn goal_id(&self) -> String {
        self.running.as_ref().map_or_else(String::new, |r| r.goal.goal_id.clone())
    }
}

/// The contract's inputs every arm takes the same way.
pub trait Arm {
    fn on_goal(&mut self, g: &TaskGoal, now: f64) -> Vec<GoalStatus>;
    fn on_cancel(&mut self, c: &GoalCancel, now: f64) -> Vec<GoalStatus>;
    fn on_heartbeat(&mut self, h: &Heartbeat, now: f64);
}

/// An arm node's `goal`, `cancel` or `heartbeat` input, decoded and given
/// to `arm`: the statuses to send, or why the message was bad. None: not
/// one of the contract's inputs (the node's own, e.g. its tick).
pub fn on_contract_input(arm: &mut impl Arm, input: &str, array: &dyn arrow_array::Array, now: f64) -> Option<Result<Vec<GoalStatus>, crate::schema::SchemaError>> {
    use crate::schema::Message;
    Some(match input {
        "goal" => TaskGoal::from_arrow(array).map(|g| arm.on_goal(&g, now)),
        "cancel" => GoalCancel::from_arrow(array).map(|c| arm.on_cancel(&c, now)),
        "heartbeat" => Heartbeat::from_arrow(array).map(|h| arm.on_heartbeat(&h, now)).map(|()| Vec::new()),
        _ => return None,
    })
}

/// An arm component's goal statuses, each logged and sent on `goal_status`
/// (the localizer and the gaze cursor follow the goal by them).
pub(crate) fn report_statuses(r: &mut crate::component::Reaction, statuses: Vec<GoalStatus>) {
    for s in statuses {
        r.log.push(format!("{} {} {}", s.goal_id, s.status.as_str(), s.message));
        r.send("goal_status", &s);
    }
}

/// The poses a goal sends the arm to, in order: its target, then the
/// second object of a two-object task.
pub fn targets(g: &TaskGoal) -> Vec<(&'static str, Pose)> {
    let mut v = vec![("target", g.target)];
    v.extend(g.secondary_target.map(|s| ("second target", s)));
    v
}

/// A drink goal at `(x, y, z)` in the base frame, due in the far future:
/// the arms' tests' goal.
#[cfg(test)]
pub(crate) fn test_goal(id: &str, x: f64, y: f64, z: f64) -> TaskGoal {
    use crate::schema::{Quaternion, Vector3};
    TaskGoal {
        goal_id: id.into(),
        task: "drink".into(),
        frame_id: "base".into(),
        target: Pose { position: Vector3 { x, y, z }, orientation: Quaternion::default() },
        deadline_host: 1e6,
        ..Default::default()
    }
}
