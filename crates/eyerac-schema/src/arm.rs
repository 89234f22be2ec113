//! The arm's state.

use super::*;

/// The arm's state as its node reports it: the end-effector pose in the
/// base frame (the first link of the eye-in-hand chain; the hand-eye
/// calibration is the second).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ArmState {
    /// Name of the base frame.
    pub frame_id: String,
    /// End effector → base.
    pub ee_pose: Pose,
    /// A goal is executing (the camera may be moving).
    pub moving: bool,
    /// The goal the arm is executing (`selection-…`), empty when none: an
    /// arm that restarted and forgot its goal says so here, however fast
    /// it came back.
    pub goal_id: String,
    /// Host seconds of the reading.
    pub timestamp: f64,
}

impl Nested for ArmState {
    fn to_row(&self) -> Row {
        Row::new().str("frame_id", &self.frame_id).child("ee_pose", &self.ee_pose).bool("moving", self.moving).str("goal_id", &self.goal_id).f64("timestamp", self.timestamp)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        Ok(Self { frame_id: r.str("frame_id")?, ee_pose: r.child("ee_pose")?, moving: r.bool("moving")?, goal_id: r.str("goal_id")?, timestamp: r.f64("timestamp")? })
    }
}

impl Message for ArmState {
    const URN: &'static str = "eyerac/v1/ArmState";
}
