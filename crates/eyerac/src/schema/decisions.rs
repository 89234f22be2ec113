//! The decisions: the matcher's result, the goal, the arm's report on it,
//! the cancel and heartbeat of the stop path, the cues the user hears.

use super::*;

/// How the matcher found (or failed to find) the object in the robot's view.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MatchMethod {
    Comparative,
    InTheWild,
}

impl MatchMethod {
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Comparative => "comparative",
            Self::InTheWild => "in-the-wild",
        }
    }
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "comparative" => Some(Self::Comparative),
            "in-the-wild" => Some(Self::InTheWild),
            _ => None,
        }
    }
}

/// Which object of a selection a match result is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ObjectRole {
    Primary,
    Secondary,
}

impl ObjectRole {
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Primary => "primary",
            Self::Secondary => "secondary",
        }
    }
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "primary" => Some(Self::Primary),
            "secondary" => Some(Self::Secondary),
            _ => None,
        }
    }
}

/// The matcher's decision for one object of one selection: a robot box, or an
/// explicit rejection with its reason. Never both.
#[derive(Debug, Clone, PartialEq)]
pub struct MatchResult {
    pub selection_id: u64,
    pub task: String,
    pub role: ObjectRole,
    pub method: Option<MatchMethod>,
    /// The matched box in the robot frame (with its class in `label`).
    pub object: Result<(BoundingBox, u32), String>,
    pub good_matches: u32,
    pub inliers: u32,
    pub score: f64,
    pub robot_frame: FrameRef,
    /// The selection's deadline (host clock, Unix s), carried on to the goal.
    pub deadline_host: f64,
    /// The object's pictogram card in the robot image (TL, TR, BR, BL
    /// pixels), where the matcher found it by its frame or its verified
    /// homography placed it: not the object's
    /// surface, so the localizer leaves its depth out.
    pub card: Option<[[f32; 2]; 4]>,
    /// Which build of the matcher, loaded when, decided (as `Selection::producer`).
    pub producer: String,
}

impl Default for MatchResult {
    fn default() -> Self {
        Self {
            selection_id: 0,
            task: String::new(),
            role: ObjectRole::Primary,
            method: None,
            object: Err(String::new()),
            good_matches: 0,
            inliers: 0,
            score: 0.0,
            robot_frame: FrameRef::default(),
            // Already past: a result nobody gave a deadline never moves the arm.
            deadline_host: 0.0,
            card: None,
            producer: String::new(),
        }
    }
}

impl Nested for MatchResult {
    fn to_row(&self) -> Row {
        let (accepted, object, class_id, rejection) = match &self.object {
            Ok((b, c)) => (true, Some(b), *c, ""),
            Err(reason) => (false, None, 0, reason.as_str()),
        };
        Row::new()
            .u64("selection_id", self.selection_id)
            .str("task", &self.task)
            .str("role", self.role.as_str())
            .str("method", self.method.map(MatchMethod::as_str).unwrap_or(""))
            .bool("accepted", accepted)
            .opt_child("object", object)
            .u32("class_id", class_id)
            .str("rejection", rejection)
            .u32("good_matches", self.good_matches)
            .u32("inliers", self.inliers)
            .f64("score", self.score)
            .child("robot_frame", &self.robot_frame)
            .f64("deadline_host", self.deadline_host)
            .f64s("card", &self.card.map_or_else(Vec::new, |q| q.iter().flatten().map(|&v| v as f64).collect()))
            .str("producer", &self.producer)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        let invalid = |field: &str, reason: String| SchemaError::Invalid { field: field.into(), reason };
        let role = r.str("role")?;
        let method = r.str("method")?;
        let accepted = r.bool("accepted")?;
        let object = match (accepted, r.opt_child::<BoundingBox>("object")?) {
            (true, Some(b)) => Ok((b, r.u32("class_id")?)),
            (false, None) => Err(r.str("rejection")?),
            (true, None) => return Err(invalid("object", "accepted without a box".into())),
            (false, Some(_)) => return Err(invalid("object", "rejected but carries a box".into())),
        };
        Ok(Self {
            selection_id: r.u64("selection_id")?,
            task: r.str("task")?,
            role: ObjectRole::parse(&role).ok_or_else(|| invalid("role", role.clone()))?,
            method: match method.as_str() {
                "" => None,
                m => Some(MatchMethod::parse(m).ok_or_else(|| invalid("method", m.into()))?),
            },
            object,
            good_matches: r.u32("good_matches")?,
            inliers: r.u32("inliers")?,
            score: r.f64("score")?,
            robot_frame: r.child("robot_frame")?,
            deadline_host: r.f64("deadline_host")?,
            card: match r.f64s("card")?.as_slice() {
                [] => None,
                v if v.len() == 8 && v.iter().all(|x| x.is_finite()) => Some([0, 1, 2, 3].map(|i| [v[2 * i] as f32, v[2 * i + 1] as f32])),
                v => return Err(invalid("card", format!("{} values, want 8 finite corner coordinates or none", v.len()))),
            },
            producer: r.str("producer")?,
        })
    }
}

impl Message for MatchResult {
    const URN: &'static str = "eyerac/v1/MatchResult";
}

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

/// What the gaze cursor tells the user (a feedback node plays it).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CueKind {
    /// Dwell completed on a pictogram.
    Selected,
    /// Dwell completed on a pictogram under a rule that asks for a second
    /// act: the task is named, nothing is selected until the user confirms.
    Confirm,
    /// The secondary object (fill cup: the target cup) was taken.
    SecondarySelected,
    /// The robot accepted the goal.
    Sent,
    /// No object matched, or no answer: nothing was sent.
    Rejected,
    /// The stop pictogram cancelled the running goal.
    Cancelled,
    /// The robot finished (succeeded, aborted or canceled).
    RobotDone,
    /// Waited too long for the secondary object.
    Timeout,
    /// A part the user depends on failed: the eye tracker, the robot
    /// camera, the arm, a model (the text says which).
    Fault,
    /// That part works again.
    Recovered,
}

impl CueKind {
    pub const ALL: [CueKind; 10] = [Self::Selected, Self::Confirm, Self::SecondarySelected, Self::Sent, Self::Rejected, Self::Cancelled, Self::RobotDone, Self::Timeout, Self::Fault, Self::Recovered];
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Selected => "selected",
            Self::Confirm => "confirm",
            Self::SecondarySelected => "secondary-selected",
            Self::Sent => "sent",
            Self::Rejected => "rejected",
            Self::Cancelled => "cancelled",
            Self::RobotDone => "robot-done",
            Self::Timeout => "timeout",
            Self::Fault => "fault",
            Self::Recovered => "recovered",
        }
    }
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.as_str() == s)
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Cue {
    pub kind: CueKind,
    pub task: String,
    /// What to say ("drink", "no matching object, look again").
    pub text: String,
    pub selection_id: u64,
    /// Host seconds.
    pub timestamp: f64,
}

impl Default for Cue {
    fn default() -> Self {
        Self { kind: CueKind::Selected, task: String::new(), text: String::new(), selection_id: 0, timestamp: 0.0 }
    }
}

impl Nested for Cue {
    fn to_row(&self) -> Row {
        Row::new().str("kind", self.kind.as_str()).str("task", &self.task).str("text", &self.text).u64("selection_id", self.selection_id).f64("timestamp", self.timestamp)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        let kind = r.str("kind")?;
        Ok(Self {
            kind: CueKind::parse(&kind).ok_or_else(|| SchemaError::Invalid { field: "kind".into(), reason: kind })?,
            task: r.str("task")?,
            text: r.str("text")?,
            selection_id: r.u64("selection_id")?,
            timestamp: r.f64("timestamp")?,
        })
    }
}

impl Message for Cue {
    const URN: &'static str = "eyerac/v1/Cue";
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

/// The messages that are decisions, not samples: a look, its match, a goal,
/// its status, a cancel, a cue. Losing one loses a command, a stop or the
/// user's feedback, so every dataflow edge carrying one declares
/// `queue_policy: backpressure` — which also keeps it on dora's lossless
/// daemon path instead of direct zenoh, which drops messages under load.
/// Images, depth and gaze are samples: the next one replaces a lost one.
/// (`tests/dataflow_edges.rs` checks every dataflow in the repository.)
pub const DECISION_URNS: [&str; 6] = [Selection::URN, MatchResult::URN, TaskGoal::URN, GoalStatus::URN, GoalCancel::URN, Cue::URN];
