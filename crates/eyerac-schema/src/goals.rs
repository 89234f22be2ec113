//! The goal and the stop path: the task sent to the arm, the arm's report
//! on it, the cancel and the heartbeat the arm halts without.

use super::*;

/// A task for the robot: where the object is in the robot base frame.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TaskGoal {
    pub goal_id: String,
    pub selection_id: u64,
    pub task: String,
    /// Name of the frame poses are in (the robot base).
    pub frame_id: String,
    pub target: Pose,
    /// Axis-aligned extent of the object's points, metres.
    pub extent: Vector3,
    pub points: PointCloud,
    /// For tasks with a second object (fill cup: the cup to pour into).
    pub secondary_target: Option<Pose>,
    pub timestamp: f64,
    /// Host clock (Unix s) after which the arm must refuse to start this
    /// goal: the user has been told by then that the selection is over.
    pub deadline_host: f64,
}

impl Nested for TaskGoal {
    fn to_row(&self) -> Row {
        Row::new()
            .str("goal_id", &self.goal_id)
            .u64("selection_id", self.selection_id)
            .str("task", &self.task)
            .str("frame_id", &self.frame_id)
            .child("target", &self.target)
            .child("extent", &self.extent)
            .child("points", &self.points)
            .opt_child("secondary_target", self.secondary_target.as_ref())
            .f64("timestamp", self.timestamp)
            .f64("deadline_host", self.deadline_host)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        Ok(Self {
            goal_id: r.str("goal_id")?,
            selection_id: r.u64("selection_id")?,
            task: r.str("task")?,
            frame_id: r.str("frame_id")?,
            target: r.child("target")?,
            extent: r.child("extent")?,
            points: r.child("points")?,
            secondary_target: r.opt_child("secondary_target")?,
            timestamp: r.f64("timestamp")?,
            deadline_host: r.f64("deadline_host")?,
        })
    }
}

impl Message for TaskGoal {
    const URN: &'static str = "eyerac/v1/TaskGoal";
}

/// Lifecycle of a task goal, as the robot node reports it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GoalState {
    Accepted,
    Executing,
    Succeeded,
    Aborted,
    Canceled,
}

impl GoalState {
    /// dora's `goal_status` vocabulary plus the two in-progress states.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Accepted => "accepted",
            Self::Executing => "executing",
            Self::Succeeded => "succeeded",
            Self::Aborted => "aborted",
            Self::Canceled => "canceled",
        }
    }
    pub fn parse(s: &str) -> Option<Self> {
        [Self::Accepted, Self::Executing, Self::Succeeded, Self::Aborted, Self::Canceled].into_iter().find(|g| g.as_str() == s)
    }
    pub fn is_terminal(self) -> bool {
        matches!(self, Self::Succeeded | Self::Aborted | Self::Canceled)
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct GoalStatus {
    pub goal_id: String,
    pub status: GoalState,
    pub message: String,
    pub timestamp: f64,
}

impl Default for GoalStatus {
    fn default() -> Self {
        Self { goal_id: String::new(), status: GoalState::Accepted, message: String::new(), timestamp: 0.0 }
    }
}

impl Nested for GoalStatus {
    fn to_row(&self) -> Row {
        Row::new().str("goal_id", &self.goal_id).str("status", self.status.as_str()).str("message", &self.message).f64("timestamp", self.timestamp)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        let status = r.str("status")?;
        Ok(Self {
            goal_id: r.str("goal_id")?,
            status: GoalState::parse(&status).ok_or_else(|| SchemaError::Invalid { field: "status".into(), reason: status })?,
            message: r.str("message")?,
            timestamp: r.f64("timestamp")?,
        })
    }
}

impl Message for GoalStatus {
    const URN: &'static str = "eyerac/v1/GoalStatus";
}

/// The goal id the localizer gives the goal of a selection, so the gaze
/// cursor can follow its status (one place for the convention).
pub fn goal_id_for(selection_id: u64) -> String {
    format!("selection-{selection_id}")
}

/// The goal id of a GoalCancel that cancels whatever goal runs: what a
/// stop look sends when the gaze cursor does not know what runs (after a
/// restart or hot swap, say). Every arm node honours it.
pub const CANCEL_ALL: &str = "*";

/// The selection a goal id was made for (see [`goal_id_for`]).
pub fn selection_of_goal(goal_id: &str) -> Option<u64> {
    goal_id.strip_prefix("selection-")?.parse().ok()
}

#[derive(Debug, Clone, Default, PartialEq)]
pub struct GoalCancel {
    pub goal_id: String,
    pub reason: String,
    pub timestamp: f64,
}

impl Nested for GoalCancel {
    fn to_row(&self) -> Row {
        Row::new().str("goal_id", &self.goal_id).str("reason", &self.reason).f64("timestamp", self.timestamp)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        Ok(Self { goal_id: r.str("goal_id")?, reason: r.str("reason")?, timestamp: r.f64("timestamp")? })
    }
}

impl Message for GoalCancel {
    const URN: &'static str = "eyerac/v1/GoalCancel";
}

/// "The user's stop path is alive and goal `goal_id` may go on": the gaze
/// cursor sends one every tick while a goal of its own may run, and only
/// while it still sees world frames and the pictogram detector's answers
/// (the stop look works). An arm that hears none for its heartbeat timeout
/// halts the goal (docs/robot-interface.md): a dead-man rule, so a crashed
/// gaze cursor, Pupil source or detector stops the arm instead of leaving
/// it deaf to the stop look. [`CANCEL_ALL`] as the id covers any goal.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Heartbeat {
    pub goal_id: String,
    /// Host seconds when it was sent.
    pub timestamp: f64,
}

impl Nested for Heartbeat {
    fn to_row(&self) -> Row {
        Row::new().str("goal_id", &self.goal_id).f64("timestamp", self.timestamp)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        Ok(Self { goal_id: r.str("goal_id")?, timestamp: r.f64("timestamp")? })
    }
}

impl Message for Heartbeat {
    const URN: &'static str = "eyerac/v1/Heartbeat";
}
