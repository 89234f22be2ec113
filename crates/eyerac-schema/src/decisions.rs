//! The decisions: the matcher's result (the goal and stop path are in
//! `goals`, the cues in `cues`), and which messages are decisions.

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

/// The messages that are decisions, not samples: a look, its match, a goal,
/// its status, a cancel, a cue. Losing one loses a command, a stop or the
/// user's feedback, so every dataflow edge carrying one declares
/// `queue_policy: backpressure` — which also keeps it on dora's lossless
/// daemon path instead of direct zenoh, which drops messages under load.
/// Images, depth and gaze are samples: the next one replaces a lost one.
/// (`tests/dataflow_edges.rs` checks every dataflow in the repository.)
pub const DECISION_URNS: [&str; 6] = [Selection::URN, MatchResult::URN, TaskGoal::URN, GoalStatus::URN, GoalCancel::URN, Cue::URN];
