//! dora operator: the gaze cursor (`eyerac::gaze_cursor`, its component
//! `gaze_cursor::component::CursorComponent`) between the
//! Pupil source, the pictogram detector, the matcher and the robot.
//!
//! Inputs: `world_image` (Image), `pictograms` (Detections), `fixation`
//! (Fixation), `gaze` (Gaze, optional: its confidence drives the eyes-shut
//! stop), `robot_camera` (CameraInfo), `objects` (Detections), `arm_state`
//! (ArmState) — the last three optional; a silent one is cued to the
//! user, and an arm state naming no goal or another while a task runs ends
//! that task —, `match_result` (MatchResult),
//! `goal_status` (GoalStatus), `tick`
//! (a timer of 100 ms or faster: timeouts and the heartbeat). Outputs:
//! `selection` (Selection), `cue` (Cue), `cancel` (GoalCancel),
//! `heartbeat` (Heartbeat: wire it to the arm, which halts without it),
//! `cutout_ahead` (Image: the cutout a dwell still running will select,
//! for the matcher to describe early; a dataflow that does not wire it
//! loses only that head start).
//! Settings (`env:` of its runtime node): `EYERAC_CATALOG`
//! (config/tasks.yml) and the `GAZE_*` numbers of
//! `CursorConfig::from_settings`. A bad setting or catalog stops the
//! operator at its first event with the reason.

use dora_operator_api::{DoraOperator, DoraOutputSender, DoraStatus, Event, register_operator};
use eyerac::gaze_cursor::component::CursorComponent;
use eyerac_operator::Operator;

register_operator!(GazeCursorOperator);

pub struct GazeCursorOperator(Operator<CursorComponent>);

impl Default for GazeCursorOperator {
    fn default() -> Self {
        let cursor = CursorComponent::from_settings(eyerac::settings::env, eyerac::clock::host_now()).map(|(mut c, lines)| {
            for line in lines {
                eprintln!("gaze-cursor: {line}");
            }
            // Which build answers from when: the load line and the selections' producer.
            c.producer = eyerac::telemetry::announce_load("gaze-cursor", "eyerac_gaze_cursor", env!("CARGO_PKG_NAME"), env!("CARGO_PKG_VERSION"));
            c
        });
        Self(Operator::new("gaze-cursor", cursor))
    }
}

impl DoraOperator for GazeCursorOperator {
    fn on_event(&mut self, event: &Event, sender: &mut DoraOutputSender) -> Result<DoraStatus, String> {
        self.0.on_event(event, sender)
    }
}
