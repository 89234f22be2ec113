//! The hand-over task's robot side: the example of a task added after the
//! paper's set (docs/adding-a-task.md), run by `operators/hand-over`.
//!
//! A task operator sits on the goal path between the localizer and the
//! arm. Goals of its task become a task-specific goal — here: grasp the
//! object at the top of its points from above, then bring it to a fixed
//! hand-over pose in front of the user (`secondary_target`). Goals of any
//! other task pass unchanged; a goal of its task that it cannot plan is
//! refused with a reason (an aborted status back to the gaze cursor), never
//! sent on half-planned.

use arrow_array::Array;

use crate::component::{Component, Dropped, Reaction};
use crate::schema::{GoalState, GoalStatus, Message, Pose, Quaternion, TaskGoal, Vector3};
use crate::settings::SettingError;

#[derive(Debug, Clone, PartialEq)]
pub struct HandOver {
    /// The catalog task this operator acts for.
    pub task: String,
    /// Where the user takes the object, robot base frame.
    pub handover: Pose,
    /// Grasp this far above the object's top, metres.
    pub grasp_clearance_m: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Decision {
    /// Not this operator's task: forwarded as it came.
    Pass(TaskGoal),
    /// This task, planned: the goal the arm gets instead.
    Plan(TaskGoal),
    /// This task, not plannable: nothing goes to the arm.
    Refuse(GoalStatus),
}

/// Tool pointing straight down (its z along the base's −z): a half turn
/// about x.
const TOP_DOWN: Quaternion = Quaternion { x: 1.0, y: 0.0, z: 0.0, w: 0.0 };

impl HandOver {
    /// From the `HANDOVER_*` settings (operators/hand-over's README table).
    pub fn from_settings(get: impl Fn(&str) -> Option<String>) -> Result<Self, SettingError> {
        Self::read(&crate::settings::Settings::new(get))
    }

    /// The settings it reads.
    pub fn settings() -> Vec<crate::settings::Declared> {
        crate::settings::declared_by(Self::read)
    }

    fn read(s: &crate::settings::Settings) -> Result<Self, SettingError> {
        let task = s.text("HANDOVER_TASK", "hand-over", "the catalog task this operator carries out");
        // In front of a user seated at the arm's left.
        let position =
            Vector3 {
                x: s.number("HANDOVER_X", 0.30, "the hand-over position in the base frame, x (m)")?, y: s.number("HANDOVER_Y", 0.25, "… y (m)")?, z: s.number("HANDOVER_Z", 0.30, "… z (m)")?
            };
        let grasp_clearance_m = s.number("HANDOVER_CLEARANCE_M", 0.0, "the grasp this far above the object's top (0–0.2)")?;
        if !(0.0..=0.2).contains(&grasp_clearance_m) {
            return Err(SettingError::new("HANDOVER_CLEARANCE_M", grasp_clearance_m, "expected 0–0.2 m"));
        }
        Ok(Self { task, handover: Pose { position, orientation: Quaternion::default() }, grasp_clearance_m })
    }

    pub fn on_goal(&self, g: TaskGoal, now: f64) -> Decision {
        if g.task != self.task {
            return Decision::Pass(g);
        }
        let refuse = |why: String| Decision::Refuse(GoalStatus { goal_id: g.goal_id.clone(), status: GoalState::Aborted, message: format!("{}: {why}", self.task), timestamp: now });
        let p = &g.target.position;
        let e = &g.extent;
        if ![p.x, p.y, p.z].iter().all(|v| v.is_finite()) {
            return refuse("target is not finite".into());
        }
        if ![e.x, e.y, e.z].iter().all(|v| v.is_finite() && *v >= 0.0) {
            return refuse(format!("object extent ({:.3}, {:.3}, {:.3}) m is not a size", e.x, e.y, e.z));
        }
        if g.secondary_target.is_some() {
            // The catalog's hand-over has no second object: such a goal was
            // made for another task definition.
            return refuse("goal already has a second target".into());
        }
        let grasp = Pose { position: Vector3 { x: p.x, y: p.y, z: p.z + e.z / 2.0 + self.grasp_clearance_m }, orientation: TOP_DOWN };
        Decision::Plan(TaskGoal { target: grasp, secondary_target: Some(self.handover), ..g })
    }
}

/// On the goal path: inputs `goal` (from the localizer) and `goal_status`
/// (from the arm, relayed as it came); outputs `goal` (its plan, or any
/// other task's goal unchanged) and `goal_status` (the arm's, and its own
/// refusals, which go back to the localizer as the arm's would).
impl Component for HandOver {
    fn name(&self) -> &'static str {
        "hand-over"
    }

    fn on_input(&mut self, input: &str, data: &dyn Array, now: f64) -> Result<Reaction, Dropped> {
        let bad = |e: crate::schema::SchemaError| Dropped::bad_input(input, e);
        let mut r = Reaction::default();
        match input {
            "goal" => match self.on_goal(TaskGoal::from_arrow(data).map_err(bad)?, now) {
                Decision::Pass(g) => r.send("goal", &g),
                Decision::Plan(g) => {
                    r.log.push(format!("{} planned: grasp at {:?}, hand over at {:?}", g.goal_id, g.target.position, g.secondary_target.as_ref().map(|p| p.position)));
                    r.send("goal", &g);
                    r.event("planned");
                }
                Decision::Refuse(s) => {
                    r.log.push(format!("{} refused: {}", s.goal_id, s.message));
                    r.send("goal_status", &s);
                    r.event("refused");
                }
            },
            "goal_status" => r.send("goal_status", &GoalStatus::from_arrow(data).map_err(bad)?),
            other => return Err(Dropped::bad_input(other, "unexpected input")),
        }
        Ok(r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::schema::PointCloud;

    fn goal(task: &str) -> TaskGoal {
        TaskGoal {
            goal_id: "selection-7".into(),
            selection_id: 7,
            task: task.into(),
            frame_id: "base".into(),
            target: Pose { position: Vector3 { x: 0.64, y: 0.02, z: 0.11 }, orientation: Quaternion::default() },
            extent: Vector3 { x: 0.04, y: 0.15, z: 0.22 },
            points: PointCloud::from_points(&[[0.64, 0.02, 0.0], [0.64, 0.02, 0.22]]),
            secondary_target: None,
            timestamp: 5.0,
            deadline_host: 20.0,
        }
    }

    fn op() -> HandOver {
        HandOver::from_settings(|_| None).unwrap()
    }

    #[test]
    fn its_task_is_planned_top_grasp_then_the_hand_over_pose() {
        let Decision::Plan(p) = op().on_goal(goal("hand-over"), 6.0) else { panic!("planned") };
        let t = &p.target.position;
        assert!((t.x - 0.64).abs() < 1e-12 && (t.y - 0.02).abs() < 1e-12 && (t.z - 0.22).abs() < 1e-12, "grasp at the top: {t:?}");
        assert_eq!(p.target.orientation, TOP_DOWN);
        let h = p.secondary_target.unwrap().position;
        assert_eq!((h.x, h.y, h.z), (0.30, 0.25, 0.30));
        // Identity, object and cloud unchanged: the gaze cursor still follows it.
        let g = goal("hand-over");
        assert_eq!((p.goal_id, p.selection_id, p.task, p.points, p.extent), (g.goal_id, g.selection_id, g.task, g.points, g.extent));
    }

    #[test]
    fn other_tasks_pass_unchanged() {
        for task in ["drink", "pick", "fill-cup"] {
            assert_eq!(op().on_goal(goal(task), 6.0), Decision::Pass(goal(task)));
        }
    }

    #[test]
    fn an_unplannable_goal_of_its_task_is_refused_with_the_reason() {
        let mut no_size = goal("hand-over");
        no_size.extent.z = f64::NAN;
        let mut two = goal("hand-over");
        two.secondary_target = Some(Pose::default());
        let mut lost = goal("hand-over");
        lost.target.position.x = f64::INFINITY;
        for (g, why) in [(no_size, "not a size"), (two, "second target"), (lost, "not finite")] {
            match op().on_goal(g, 6.0) {
                Decision::Refuse(s) => {
                    assert_eq!((s.goal_id.as_str(), s.status), ("selection-7", GoalState::Aborted));
                    assert!(s.message.contains(why), "{}", s.message);
                }
                d => panic!("{why}: {d:?}"),
            }
        }
    }

    #[test]
    fn the_hand_over_component_plans_relays_refuses_and_drops_what_it_cannot_read() {
        let mut c = op();
        let planned = c.on_input("goal", goal("hand-over").to_arrow().as_ref(), 6.0).unwrap();
        assert_eq!((planned.sent.len(), planned.sent[0].0, planned.events.as_slice()), (1, "goal", [("planned".to_string(), 1)].as_slice()));
        assert!(TaskGoal::from_arrow(planned.sent[0].1.as_ref()).unwrap().secondary_target.is_some());
        let passed = c.on_input("goal", goal("drink").to_arrow().as_ref(), 6.0).unwrap();
        assert_eq!(TaskGoal::from_arrow(passed.sent[0].1.as_ref()).unwrap(), goal("drink"));
        assert!(passed.events.is_empty() && passed.log.is_empty());
        let mut lost = goal("hand-over");
        lost.target.position.z = f64::NAN;
        let refused = c.on_input("goal", lost.to_arrow().as_ref(), 6.0).unwrap();
        assert_eq!((refused.sent[0].0, refused.events.as_slice()), ("goal_status", [("refused".to_string(), 1)].as_slice()));
        assert_eq!(GoalStatus::from_arrow(refused.sent[0].1.as_ref()).unwrap().status, GoalState::Aborted);
        let status = GoalStatus { goal_id: "selection-7".into(), status: GoalState::Executing, message: String::new(), timestamp: 6.5 };
        let relayed = c.on_input("goal_status", status.to_arrow().as_ref(), 7.0).unwrap();
        assert_eq!(GoalStatus::from_arrow(relayed.sent[0].1.as_ref()).unwrap(), status);
        // A status where a goal belongs, and an input it does not declare:
        // dropped, named, nothing sent.
        let wrong = c.on_input("goal", status.to_arrow().as_ref(), 7.0).unwrap_err();
        assert!(wrong.kind == "bad-input" && wrong.why.starts_with("goal: "), "{wrong:?}");
        assert_eq!(c.on_input("tick", status.to_arrow().as_ref(), 7.0).unwrap_err().kind, "bad-input");
    }

    #[test]
    fn settings_move_the_hand_over_pose_and_bad_ones_are_named() {
        let get = |k: &str| match k {
            "HANDOVER_X" => Some("0.2".to_string()),
            "HANDOVER_TASK" => Some("give".to_string()),
            _ => None,
        };
        let o = HandOver::from_settings(get).unwrap();
        assert_eq!((o.task.as_str(), o.handover.position.x), ("give", 0.2));
        let bad = HandOver::from_settings(|k: &str| (k == "HANDOVER_Z").then(|| "high".to_string())).unwrap_err();
        assert_eq!(bad.key, "HANDOVER_Z", "{bad}");
        let far = HandOver::from_settings(|k: &str| (k == "HANDOVER_CLEARANCE_M").then(|| "0.5".to_string())).unwrap_err();
        assert_eq!(far.key, "HANDOVER_CLEARANCE_M", "{far}");
    }
}
