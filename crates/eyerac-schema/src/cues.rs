//! The cues the gaze cursor tells the user (a feedback node plays them).

use super::*;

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
