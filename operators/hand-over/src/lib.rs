//! dora operator: the example task operator (`eyerac::hand_over`), on the
//! goal path between the localizer and the arm. Inputs: `goal` (TaskGoal,
//! from the localizer), `goal_status` (GoalStatus, from the arm). Outputs:
//! `goal` (the hand-over plan for its task, every other goal unchanged) and
//! `goal_status` (the arm's reports relayed, plus its own refusals), which
//! goes back to the localizer as the arm's would. Settings (`env:`):
//! `HANDOVER_TASK`, `HANDOVER_X/Y/Z`, `HANDOVER_CLEARANCE_M`.

use arrow_array::Array;
use dora_operator_api::{DoraOperator, DoraOutputSender, DoraStatus, Event, register_operator};
use eyerac::hand_over::{Decision, HandOver};
use eyerac::pupil::clock::host_now;
use eyerac::schema::{GoalStatus, Message, TaskGoal};
use eyerac::telemetry::Counters;

register_operator!(HandOverOperator);

pub struct HandOverOperator {
    task: Result<HandOver, eyerac::settings::SettingError>,
    counters: Counters,
}

impl Default for HandOverOperator {
    fn default() -> Self {
        let task = HandOver::from_settings(eyerac::settings::env);
        match &task {
            Ok(t) => {
                eprintln!("hand-over: task {:?}, hand-over at {:?}", t.task, t.handover.position);
                // Its goals carry no producer field: the load line only.
                let _ = eyerac::telemetry::announce_load("hand-over", "eyerac_hand_over", env!("CARGO_PKG_NAME"), env!("CARGO_PKG_VERSION"));
            }
            Err(e) => eprintln!("hand-over: cannot start: {e}"),
        }
        Self { task, counters: Counters::new("hand-over") }
    }
}

impl DoraOperator for HandOverOperator {
    fn on_event(&mut self, event: &Event, sender: &mut DoraOutputSender) -> Result<DoraStatus, String> {
        let op = self.task.as_ref().map_err(|e| format!("hand-over: {e}"))?;
        match event {
            Event::Input { id, data, .. } => {
                self.counters.received(id);
                let a: &dyn Array = data.as_array().as_ref();
                match *id {
                    "goal" => match TaskGoal::from_arrow(a) {
                        Ok(g) => match op.on_goal(g, host_now()) {
                            Decision::Pass(g) => {
                                sender.send("goal", g.to_arrow())?;
                                self.counters.sent("goal");
                            }
                            Decision::Plan(g) => {
                                eprintln!("hand-over: {} planned: grasp at {:?}, hand over at {:?}", g.goal_id, g.target.position, g.secondary_target.as_ref().map(|p| p.position));
                                sender.send("goal", g.to_arrow())?;
                                self.counters.sent("goal");
                                self.counters.event("planned");
                            }
                            Decision::Refuse(s) => {
                                eprintln!("hand-over: {} refused: {}", s.goal_id, s.message);
                                sender.send("goal_status", s.to_arrow())?;
                                self.counters.sent("goal_status");
                                self.counters.event("refused");
                            }
                        },
                        Err(e) => self.counters.dropped("malformed-message", &format!("goal: {e}")),
                    },
                    "goal_status" => match GoalStatus::from_arrow(a) {
                        Ok(s) => {
                            sender.send("goal_status", s.to_arrow())?;
                            self.counters.sent("goal_status");
                        }
                        Err(e) => self.counters.dropped("malformed-message", &format!("goal_status: {e}")),
                    },
                    other => self.counters.dropped("unknown-input", &other.to_string()),
                }
            }
            Event::InputParseError { id, error } => self.counters.dropped("unparsable-input", &format!("{id}: {error}")),
            Event::Stop => {
                println!("{}", self.counters.summary_line());
                return Ok(DoraStatus::Stop);
            }
            _ => {}
        }
        Ok(DoraStatus::Continue)
    }
}
