//! dora operator: the example task operator (`eyerac::hand_over`, its
//! `Component`), on the goal path between the localizer and the arm.
//! Inputs: `goal` (TaskGoal, from the localizer), `goal_status` (GoalStatus,
//! from the arm). Outputs: `goal` (the hand-over plan for its task, every
//! other goal unchanged) and `goal_status` (the arm's reports relayed, plus
//! its own refusals), which goes back to the localizer as the arm's would.
//! Settings (`env:`): `HANDOVER_TASK`, `HANDOVER_X/Y/Z`,
//! `HANDOVER_CLEARANCE_M`.

use dora_operator_api::{DoraOperator, DoraOutputSender, DoraStatus, Event, register_operator};
use eyerac::hand_over::HandOver;
use eyerac_operator::Operator;

register_operator!(HandOverOperator);

pub struct HandOverOperator(Operator<HandOver>);

impl Default for HandOverOperator {
    fn default() -> Self {
        let op = Operator::new("hand-over", HandOver::from_settings(eyerac::settings::env));
        if let Some(t) = op.component() {
            eprintln!("hand-over: task {:?}, hand-over at {:?}", t.task, t.handover.position);
            // Its goals carry no producer field: the load line only.
            let _ = eyerac::telemetry::announce_load("hand-over", "eyerac_hand_over", env!("CARGO_PKG_NAME"), env!("CARGO_PKG_VERSION"));
        }
        Self(op)
    }
}

impl DoraOperator for HandOverOperator {
    fn on_event(&mut self, event: &Event, sender: &mut DoraOutputSender) -> Result<DoraStatus, String> {
        self.0.on_event(event, sender)
    }
}
