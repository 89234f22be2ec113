//! The OpenArm adapter as a dataflow component (`nodes/openarm-adapter`):
//! the arm contract's inputs (`goal`, `cancel`, `heartbeat`), the FK's
//! `hand_pose` and the `tick` that drives the IK in; `target_right`,
//! `arm_state` and every `goal_status` out (each status logged). At the
//! end: how close each goal brought the hand, and how the stops went.

use arrow_array::Array;

use super::{OpenArm, pose_from_arrow, pose_to_arrow};
use crate::component::{Component, Dropped, Reaction};

impl Component for OpenArm {
    fn name(&self) -> &'static str {
        "openarm-adapter"
    }

    fn on_input(&mut self, input: &str, data: &dyn Array, now: f64) -> Result<Reaction, Dropped> {
        let bad = |e: crate::schema::SchemaError| Dropped::bad_input(input, e);
        let mut r = Reaction::default();
        let statuses = match super::super::on_contract_input(self, input, data, now) {
            Some(statuses) => statuses.map_err(bad)?,
            None => match input {
                "hand_pose" => pose_from_arrow(data).and_then(|p| self.on_hand_pose(p, now)).map_err(bad)?,
                "tick" => {
                    let tick = self.tick(now);
                    if let Some(target) = tick.target {
                        r.sent.push(("target_right", pose_to_arrow(target)));
                    }
                    if let Some(state) = self.state(now) {
                        r.send("arm_state", &state);
                    }
                    tick.statuses
                }
                other => return Err(Dropped::bad_input(other, "unexpected input")),
            },
        };
        super::super::report_statuses(&mut r, statuses);
        Ok(r)
    }

    fn finish(&mut self) -> Result<Reaction, crate::component::FinishError> {
        let mut r = Reaction::default();
        for g in &self.reached {
            let ([tx, ty, tz], [hx, hy, hz]) = (g.target_base_m, g.hand_base_m);
            r.log.push(format!("{} target ({tx:.3}, {ty:.3}, {tz:.3}) hand ({hx:.3}, {hy:.3}, {hz:.3}) m: {:.1} cm", g.goal_id, g.error_m * 100.0));
        }
        let gate = self.gate();
        let stop_ms = self.cancel_stops_s.iter().fold(f64::NAN, |m, s| m.max(s * 1e3));
        r.log.push(format!(
            "{} reached, {} aborted ({} halted by the dead-man rule); {} cancels, hand still {stop_ms:.0} ms after the cancel at most; {} stops not confirmed",
            gate.completed,
            gate.aborted,
            gate.halted,
            self.cancel_stops_s.len(),
            self.stops_unconfirmed
        ));
        Ok(r)
    }
}
