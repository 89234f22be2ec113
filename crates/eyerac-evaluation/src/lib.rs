//! EyeRAC's evaluation: what the system decided, scored against the
//! simulator's truth. It owns the SU benchmark's records and scoring (here),
//! the in-process chain ([`in_process`]), the detector, matcher and
//! localizer benchmarks and the natural-viewing judge. It sits on top: it
//! may import the production libraries (`eyerac`) and the simulators
//! (`eyerac-sim`); nothing in production imports it.
//!
//! SU-case evaluation (the paper's Table 4, through the real dataflow):
//! what the pipeline decided for each look, recorded as it happened, then
//! scored against the scene simulator's ground truth.
//!
//! The recorder node turns the decision messages it sees into [`Record`]s
//! (one JSON line each, stamped with the host clock on arrival);
//! [`score`] pairs them per selection and asks the scenario what was true:
//! which object the user meant (the gaze script), which object carries the
//! pictogram the gaze cursor selected, which object the matched robot box
//! is on, and how far the goal is from that object's centre.

use std::collections::BTreeMap;

use arrow_array::Array;
use serde::{Deserialize, Serialize};

use eyerac::schema::iou_xywh;
use eyerac::schema::{GoalState, GoalStatus, MatchResult, Message, ObjectRole, SchemaError, Selection, TaskGoal, selection_of_goal};
use eyerac::stats::percentile;
use eyerac_sim::scene::scenario::Scenario;
use eyerac_sim::scene::truth::FrameTruth;

pub use error::EvalError;

/// One decision message as the recorder saw it; `rx` is the host clock
/// (Unix s) on arrival.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Record {
    Selection {
        rx: f64,
        selection_id: u64,
        task: String,
        frame_index: u64,
        pictogram: [f32; 4],
        dwell_end_host: f64,
    },
    /// `method`: comparative or in-the-wild (empty where none applied).
    Match {
        rx: f64,
        selection_id: u64,
        role: String,
        object: Option<[f32; 4]>,
        reason: String,
        robot_frame_index: u64,
        /// Host time the robot frame matched on was taken (0 in records
        /// written before it was kept).
        #[serde(default)]
        robot_frame_host: f64,
        inliers: u32,
        #[serde(default)]
        method: String,
    },
    Goal {
        rx: f64,
        selection_id: u64,
        task: String,
        position: [f64; 3],
    },
    /// `at`: the sender's own timestamp (the arm's clock for its reports).
    Status {
        rx: f64,
        goal_id: String,
        status: String,
        message: String,
        #[serde(default)]
        at: f64,
    },
    /// A cue the gaze cursor gave the user (`cue`: its kind).
    Cue {
        rx: f64,
        cue: String,
        task: String,
        text: String,
        selection_id: u64,
    },
    /// A GoalCancel on its way to the arm (the fault matrix times stops by
    /// it); `at`: when the gaze cursor made it (its dwell completed).
    Cancel {
        rx: f64,
        goal_id: String,
        reason: String,
        #[serde(default)]
        at: f64,
    },
    /// An arm state: the hand in the base frame, whether it moves, the
    /// goal it runs; `at`: the arm's own timestamp.
    Arm {
        rx: f64,
        goal_id: String,
        hand: [f64; 3],
        moving: bool,
        at: f64,
    },
}

impl Record {
    /// The record of input `id` (`selection`, `match_result`, `goal`,
    /// `goal_status`, `cue`, `cancel`, `arm_state`); None for other inputs.
    pub fn from_input(id: &str, array: &dyn Array, rx: f64) -> Result<Option<Record>, SchemaError> {
        Ok(Some(match id {
            "selection" => Self::selection(&Selection::from_arrow(array)?, rx),
            "match_result" => Self::match_result(&MatchResult::from_arrow(array)?, rx),
            "goal" => Self::goal(&TaskGoal::from_arrow(array)?, rx),
            "goal_status" => Self::status(&GoalStatus::from_arrow(array)?, rx),
            "cue" => {
                let c = eyerac::schema::Cue::from_arrow(array)?;
                Record::Cue { rx, cue: c.kind.as_str().into(), task: c.task, text: c.text, selection_id: c.selection_id }
            }
            "cancel" => {
                let c = eyerac::schema::GoalCancel::from_arrow(array)?;
                Record::Cancel { rx, goal_id: c.goal_id, reason: c.reason, at: c.timestamp }
            }
            "arm_state" => {
                let a = eyerac::schema::ArmState::from_arrow(array)?;
                let p = a.ee_pose.position;
                Record::Arm { rx, goal_id: a.goal_id, hand: [p.x, p.y, p.z], moving: a.moving, at: a.timestamp }
            }
            _ => return Ok(None),
        }))
    }

    pub fn selection(s: &Selection, rx: f64) -> Record {
        Record::Selection { rx, selection_id: s.selection_id, task: s.task.clone(), frame_index: s.cutout.frame.frame_index, pictogram: s.pictogram.xywh(), dwell_end_host: s.dwell_end_host }
    }

    pub fn match_result(m: &MatchResult, rx: f64) -> Record {
        let (object, reason) = match &m.object {
            Ok((b, _)) => (Some(b.xywh()), String::new()),
            Err(why) => (None, why.clone()),
        };
        Record::Match {
            rx,
            selection_id: m.selection_id,
            role: m.role.as_str().into(),
            object,
            reason,
            robot_frame_index: m.robot_frame.frame_index,
            robot_frame_host: m.robot_frame.host_timestamp,
            inliers: m.inliers,
            method: m.method.map(|k| k.as_str().to_string()).unwrap_or_default(),
        }
    }

    pub fn goal(g: &TaskGoal, rx: f64) -> Record {
        let p = &g.target.position;
        Record::Goal { rx, selection_id: g.selection_id, task: g.task.clone(), position: [p.x, p.y, p.z] }
    }

    pub fn status(s: &GoalStatus, rx: f64) -> Record {
        Record::Status { rx, goal_id: s.goal_id.clone(), status: s.status.as_str().into(), message: s.message.clone(), at: s.timestamp }
    }
}

/// What became of one selection.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Outcome {
    pub selection_id: u64,
    pub task: String,
    /// Scenario time of the selection's world frame, s.
    pub t: f64,
    /// The object the gaze script was looking at (None: not a pictogram).
    pub intended: Option<String>,
    /// The object whose pictogram the gaze cursor selected (box overlap).
    pub selected: Option<String>,
    /// The object under the matched robot box; None when nothing matched
    /// or the box is on no object.
    pub matched: Option<String>,
    /// Why it was not sent: the matcher's reason when it rejected, else the
    /// last status message of a matched selection that got no goal (the
    /// localizer's refusal); empty when sent.
    pub rejection: String,
    /// A goal went to the robot.
    pub sent: bool,
    /// Sent, and for the object the user meant with the task of its
    /// pictogram (never where the robot sees another scene).
    pub correct: bool,
    /// Goal position against the matched object's true centre, mm.
    pub error_mm: Option<f64>,
    /// The robot's last status for the goal.
    pub final_status: String,
    /// dwell complete → selection arrives, ms.
    pub selection_ms: f64,
    /// selection → match result, ms.
    pub match_ms: Option<f64>,
    /// match result → goal, ms.
    pub goal_ms: Option<f64>,
    /// dwell complete → goal, ms.
    pub total_ms: Option<f64>,
}

/// `[x, y, w, h]` as a box, for the matcher's IoU.
/// The id whose box overlaps `b` most, if by at least half (IoU ≥ 0.5).
fn best_overlap<'a>(b: [f32; 4], candidates: impl Iterator<Item = (&'a str, Option<[u32; 4]>)>) -> Option<String> {
    let b = b.map(f64::from);
    candidates.filter_map(|(id, c)| c.map(|c| (id, iou_xywh(b, c.map(f64::from))))).filter(|(_, v)| *v >= 0.5).max_by(|x, y| x.1.total_cmp(&y.1)).map(|(id, _)| id.to_string())
}

/// What a robot box on no object is scored as.
pub const NO_OBJECT: &str = "(no object)";

/// The object under box `b` of robot frame `index` (`(no object)` when the
/// box is on none).
pub fn robot_object(s: &Scenario, index: u64, robot_fps: f64, b: [f32; 4]) -> String {
    let robot = s.robot_truth(index, index as f64 / robot_fps);
    best_overlap(b, robot.objects.iter().map(|o| (o.id.as_str(), o.bbox))).unwrap_or_else(|| NO_OBJECT.into())
}

/// The distance between two points in metres, in mm.
fn mm_apart(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    nalgebra::Vector3::from(*a).metric_distance(&nalgebra::Vector3::from(*b)) * 1e3
}

/// How near its centre a goal must be to count as sent to an object its
/// box only partly covers.
pub const GOAL_ON_OBJECT_MM: f64 = 50.0;

/// For a box on no object by half its union (a trained detector's loose
/// box on a thin fork): the object it overlaps at all whose true centre is
/// within [`GOAL_ON_OBJECT_MM`] of the goal `p` (base frame, m) — the robot
/// was sent to it. None where there is none.
pub fn object_of_goal(s: &Scenario, index: u64, robot_fps: f64, b: [f32; 4], p: [f64; 3]) -> Option<String> {
    let robot = s.robot_truth(index, index as f64 / robot_fps);
    let bb = b.map(f64::from);
    robot
        .objects
        .iter()
        .filter(|o| o.bbox.is_some_and(|c| iou_xywh(bb, c.map(f64::from)) > 0.0))
        .map(|o| (o, mm_apart(&p, &o.position)))
        .filter(|(_, d)| *d <= GOAL_ON_OBJECT_MM)
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(o, _)| o.id.clone())
}

/// The simulated frames a run's messages name: frame index → scenario time
/// is `index / fps`, within one period (`scene::frame_clock`: a simulator
/// behind its rate drops frames rather than renumbering them, so a loaded
/// host cannot shift the truth a frame is scored against further; boxes
/// matched by overlap absorb the period).
#[derive(Debug, Clone, Copy)]
pub struct Clocks {
    pub user_fps: f64,
    pub robot_fps: f64,
}

/// Pairs `records` per selection and scores them against `s`'s truth.
/// `user_truth` gives the user's frame truth at (index, t) — the scenario's
/// render, passed in so tests can stand in for it.
pub fn score(s: &Scenario, records: &[Record], clocks: Clocks, mut user_truth: impl FnMut(u64, f64) -> Result<FrameTruth, EvalError>) -> Result<Vec<Outcome>, EvalError> {
    let mut out = Vec::new();
    for r in records {
        let Record::Selection { rx, selection_id, task, frame_index, pictogram, dwell_end_host } = r else { continue };
        let id = *selection_id;
        let t = *frame_index as f64 / clocks.user_fps;
        let truth = user_truth(*frame_index, t)?;
        let intended = truth.gaze.as_ref().and_then(|g| g.intended.strip_prefix("pictogram:")).map(str::to_string);
        let selected = best_overlap(*pictogram, truth.pictograms.iter().map(|p| (p.object_id.as_str(), p.bbox)));
        let primary = records.iter().find(|m| matches!(m, Record::Match { selection_id, role, .. } if *selection_id == id && role == ObjectRole::Primary.as_str()));
        let (mut matched, mut rejection, mut match_rx) = (None, String::new(), None);
        if let Some(Record::Match { rx, object, reason, robot_frame_index, .. }) = primary {
            match_rx = Some(*rx);
            rejection = reason.clone();
            if let Some(b) = object {
                matched = Some(robot_object(s, *robot_frame_index, clocks.robot_fps, *b));
            }
        }
        let goal = records.iter().find_map(|g| match g {
            Record::Goal { rx, selection_id, position, .. } if *selection_id == id => Some((*rx, *position)),
            _ => None,
        });
        if matched.as_deref() == Some(NO_OBJECT)
            && let (Some((_, p)), Some(Record::Match { object: Some(b), robot_frame_index, .. })) = (goal, primary)
            && let Some(o) = object_of_goal(s, *robot_frame_index, clocks.robot_fps, *b, p)
        {
            matched = Some(o);
        }
        let error_mm = goal.zip(matched.as_ref()).and_then(|((_, p), m)| {
            let o = s.robot_truth(0, 0.0).objects.into_iter().find(|o| &o.id == m)?;
            Some(mm_apart(&p, &o.position))
        });
        let (final_status, final_message) = records
            .iter()
            .filter_map(|st| match st {
                Record::Status { goal_id, status, message, .. } if selection_of_goal(goal_id) == Some(id) => Some((status.clone(), message.clone())),
                _ => None,
            })
            .next_back()
            .unwrap_or_default();
        let sent = goal.is_some();
        if !sent && rejection.is_empty() && matched.is_some() && !final_message.is_empty() {
            rejection = format!("{NOT_SENT}{final_message}");
        }
        // Ids name objects within a scene: where the robot sees another
        // table (SU3), no robot box is the user's object.
        let same_scene = s.spec.user.scene == s.spec.robot.scene;
        let meant = same_scene && intended.is_some() && intended == selected;
        out.push(Outcome {
            selection_id: id,
            task: task.clone(),
            t,
            correct: sent && meant && matched == intended,
            intended,
            selected,
            matched,
            rejection,
            sent,
            error_mm,
            final_status,
            selection_ms: (rx - dwell_end_host) * 1e3,
            match_ms: match_rx.map(|m| (m - rx) * 1e3),
            goal_ms: goal.zip(match_rx).map(|((g, _), m)| (g - m) * 1e3),
            total_ms: goal.map(|(g, _)| (g - dwell_end_host) * 1e3),
        });
    }
    Ok(out)
}

/// How far a run has got: selections seen, and how many of the first `n`
/// are answered — rejected by the matcher, or their goal ended (any
/// terminal status, the localizer's refusals included).
pub fn answered(records: &[Record], n: usize) -> (usize, usize) {
    let ids: Vec<u64> = records.iter().filter_map(|r| if let Record::Selection { selection_id, .. } = r { Some(*selection_id) } else { None }).collect();
    let done = |id: u64| {
        records.iter().any(|r| match r {
            Record::Match { selection_id, role, object: None, .. } => *selection_id == id && role == ObjectRole::Primary.as_str(),
            Record::Status { goal_id, status, .. } => selection_of_goal(goal_id) == Some(id) && GoalState::parse(status).is_some_and(GoalState::is_terminal),
            _ => false,
        })
    };
    (ids.len(), ids.iter().take(n).filter(|&&id| done(id)).count())
}

/// The records of the first `n` selections' run: later selections (made
/// while the run was being stopped) are left out; answers are kept.
pub fn first_selections(records: &[Record], n: usize) -> Vec<Record> {
    let mut seen = 0;
    records
        .iter()
        .filter(|r| {
            if matches!(r, Record::Selection { .. }) {
                seen += 1;
                seen <= n
            } else {
                true
            }
        })
        .cloned()
        .collect()
}

/// How a matched selection's refusal behind the matcher begins.
const NOT_SENT: &str = "matched, not sent: ";

/// A rejection's kind: the reason up to its details, figures as `n`; a
/// comparative rejection followed by the in-the-wild one keeps both.
fn rejection_kind(reason: &str) -> String {
    if let Some((comparative, wild)) = reason.split_once("; in the wild: ") {
        return format!("{}; in the wild: {}", rejection_kind(comparative), rejection_kind(wild));
    }
    if let Some(why) = reason.strip_prefix(NOT_SENT) {
        return format!("{NOT_SENT}{}", rejection_kind(why));
    }
    let head = reason.split([':', '(', ';']).next().unwrap_or_default().trim();
    let mut out = String::new();
    let mut in_number = false;
    for c in head.chars() {
        if c.is_ascii_digit() {
            if !in_number {
                out.push('n');
            }
            in_number = true;
        } else {
            in_number = false;
            out.push(c);
        }
    }
    out
}

/// p50 / p95 / p99 of a latency stage, ms (NaN where there is none).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Spread {
    pub n: usize,
    pub p50: f64,
    pub p95: f64,
    pub p99: f64,
}

impl Spread {
    pub fn of(v: &[f64]) -> Self {
        Self { n: v.len(), p50: percentile(v, 0.5), p95: percentile(v, 0.95), p99: percentile(v, 0.99) }
    }
}

/// One SU case's figures, in the paper's terms plus ours.
#[derive(Debug, Clone, Serialize)]
pub struct CaseSummary {
    pub case: String,
    /// Selections the gaze cursor made (the paper's "measurements").
    pub measurements: usize,
    /// Looks whose selected pictogram is the one the user meant.
    pub selected_right: usize,
    /// The matcher chose a robot box.
    pub matched: usize,
    /// A goal went to the robot (the paper's "sent").
    pub sent: usize,
    pub correct: usize,
    /// Sent for the wrong object (or a pictogram the user did not mean).
    pub false_sends: usize,
    /// Per intended object: (looks, correct sends).
    pub per_object: BTreeMap<String, (usize, usize)>,
    /// Why the matcher rejected, with counts.
    pub rejections: BTreeMap<String, usize>,
    pub error_mm: Spread,
    pub selection_ms: Spread,
    pub match_ms: Spread,
    pub goal_ms: Spread,
    pub total_ms: Spread,
}

impl CaseSummary {
    pub fn of(case: &str, outcomes: &[Outcome]) -> Self {
        let mut per_object: BTreeMap<String, (usize, usize)> = BTreeMap::new();
        let mut rejections: BTreeMap<String, usize> = BTreeMap::new();
        for o in outcomes {
            let e = per_object.entry(o.intended.clone().unwrap_or_else(|| "(not a pictogram)".into())).or_default();
            e.0 += 1;
            e.1 += o.correct as usize;
            if !o.rejection.is_empty() {
                *rejections.entry(rejection_kind(&o.rejection)).or_default() += 1;
            }
        }
        let col = |f: &dyn Fn(&Outcome) -> Option<f64>| outcomes.iter().filter_map(f).collect::<Vec<_>>();
        Self {
            case: case.into(),
            measurements: outcomes.len(),
            selected_right: outcomes.iter().filter(|o| o.intended.is_some() && o.intended == o.selected).count(),
            matched: outcomes.iter().filter(|o| o.matched.is_some()).count(),
            sent: outcomes.iter().filter(|o| o.sent).count(),
            correct: outcomes.iter().filter(|o| o.correct).count(),
            false_sends: outcomes.iter().filter(|o| o.sent && !o.correct).count(),
            per_object,
            rejections,
            error_mm: Spread::of(&col(&|o| o.error_mm.filter(|_| o.correct))),
            selection_ms: Spread::of(&col(&|o| Some(o.selection_ms))),
            match_ms: Spread::of(&col(&|o| o.match_ms)),
            goal_ms: Spread::of(&col(&|o| o.goal_ms)),
            total_ms: Spread::of(&col(&|o| o.total_ms)),
        }
    }

    /// Sent share of measurements, %.
    pub fn sent_rate(&self) -> f64 {
        100.0 * self.sent as f64 / self.measurements.max(1) as f64
    }

    /// Correct share of sent, % (NaN when nothing was sent).
    pub fn success_rate(&self) -> f64 {
        if self.sent == 0 { f64::NAN } else { 100.0 * self.correct as f64 / self.sent as f64 }
    }
}

/// The paper's Table 4 (shared/docs/original-framework.md): measurements,
/// sent %, success % (SU3: every send was false).
pub const PAPER_TABLE4: [(&str, usize, f64, f64); 4] = [("SU1", 74, 47.3, 97.1), ("SU2", 102, 57.8, 92.8), ("SU3.1", 95, 47.4, 0.0), ("SU3.2", 98, 57.4, 0.0)];

pub mod card_finder;
pub mod detector;
mod error;
pub mod fuzz;
pub mod in_process;
pub mod localizer;
pub mod matcher;
pub mod natural_viewing;

#[cfg(test)]
mod tests;
