//! The gaze cursor: turns Pupil fixations and pictogram detections into
//! task selections, by dwell time, with the cutout of the user's view that
//! shows the object; follows the selection until the robot is done.
//!
//! Time: pairing uses the eye tracker's clock (fixations and world frames
//! both carry Pupil time); staleness and timeouts use the host clock passed
//! in as `now`. Nothing here blocks or reads a clock itself, so every
//! behaviour is reproducible in tests.
//!
//! State machine: idle → (dwell on a pictogram) → [awaiting confirmation:
//! the `LookAgain` rule, until the user looks away and back] → [awaiting
//! secondary] →
//! pending (selection sent, waiting for the matcher and the robot) → busy
//! (goal accepted; only the stop pictogram acts) → idle.
//!
//! While a goal of its own may run (pending, busy) the cursor sends a
//! heartbeat the arm needs to keep moving, as long as the stop path is
//! alive ([`supervision`]); a lost stop path, or the user's eyes shut for
//! `eyes_closed_stop_s`, cancels the goal. Lost and returning parts are
//! told to the user as cues.
//!
//! Here: the states and the inputs. The dwell and its confirmation in
//! `dwell.rs`, making a selection in `select.rs`, following it to its end
//! in `answers.rs`, what keeps a running task safe in `safety.rs`.

use std::collections::{BTreeSet, VecDeque};

use crate::catalog::{Action, Catalog, Task};
use crate::schema::{
    ArmState, BoundingBox, CANCEL_ALL, Cue, CueKind, Detections, Fixation, FrameRef, Gaze, GoalCancel, GoalState, GoalStatus, Heartbeat, Image, MatchResult, Selection, encoding, goal_id_for,
    selection_of_goal,
};

mod answers;
pub mod component;
mod config;
mod dwell;
mod geometry;
mod safety;
mod select;
pub mod supervision;
pub use config::{CursorConfig, SelectionRule};
use geometry::*;
pub use geometry::{crop, cutout_bounds, norm_to_px};
use supervision::{Part, Supervision};

/// Heartbeats are sent at most this often (the cursor ticks on every event).
pub const HEARTBEAT_PERIOD_S: f64 = 0.05;

#[derive(Debug, Clone, PartialEq)]
pub enum Output {
    Selection(Selection),
    /// The cutout a dwell still running will select, ahead of its selection.
    CutoutAhead(Image),
    Cue(Cue),
    Cancel(GoalCancel),
    /// The stop path is alive and this goal may go on.
    Heartbeat(Heartbeat),
}

/// What the gaze rests on in one paired frame.
#[derive(Debug, Clone, PartialEq)]
enum Target {
    Pictogram { task: String, bbox: BoundingBox },
    Point { x: f64, y: f64 },
}

impl Target {
    /// Whether `other` goes on this run's dwell. A pictogram: the same task
    /// on the same card, `other`'s centre inside this box. A card moves
    /// little from one frame to the next, while one fixation id can drift
    /// from a card to another of the same task (Pupil's dispersion bound,
    /// 3°, spans a gap between cards): a dwell split between two cards
    /// selects neither, and a selection's cutout shows the card dwelt on.
    fn same_as(&self, other: &Target) -> bool {
        match (self, other) {
            (Target::Pictogram { task: a, bbox: p }, Target::Pictogram { task: b, bbox: q }) => {
                let (cx, cy) = centre(q);
                a == b && inside(p, cx, cy, 0.0)
            }
            (Target::Point { .. }, Target::Point { .. }) => true,
            _ => false,
        }
    }
}

/// Dwell over a run of one fixation id on one target.
#[derive(Debug, Clone)]
struct Run {
    fixation_id: u64,
    target: Target,
    start: f64,
    end: f64,
    frame_index: u64,
    fired: bool,
    /// The cutout this run's selection will carry, once taken.
    taken: Option<Taken>,
}

/// A cutout of the user's view: its image, its origin in the world frame,
/// and the pictogram box it was cut around (in world pixels; none for a
/// secondary object looked at without one).
#[derive(Debug, Clone)]
struct Taken {
    cutout: Image,
    x: u32,
    y: u32,
    pictogram: Option<BoundingBox>,
}

/// Why a cutout could not be taken.
enum NoCutout {
    /// The frame's image has left the buffer.
    NoImage,
    /// The box (or the point's square) lies outside the frame.
    Empty,
}

#[derive(Debug, Clone)]
struct Draft {
    task: Task,
    selection: Selection,
    /// The fixation that selected the primary: a secondary needs a newer one.
    fixation_id: u64,
}

#[derive(Debug, Clone)]
enum State {
    Idle,
    /// `LookAgain`: the dwell named a task; `first` is its run (its cutout
    /// taken), whether the gaze has since been off that card: a
    /// fixation elsewhere, or confident gaze outside the card's box for
    /// `confirm_away_s` since `off_since` (Pupil clock; a look away too
    /// short to make a fixation, not a blink: shut eyes give no confident
    /// gaze). `frame_size`: the pixels the card's box is in.
    /// `left_at`: when the gaze left it (Pupil clock).
    AwaitingConfirmation {
        task: Box<Task>,
        first: Box<Run>,
        deadline: f64,
        left_at: Option<f64>,
        off_since: Option<f64>,
        frame_size: (u32, u32),
    },
    AwaitingSecondary {
        draft: Box<Draft>,
        deadline: f64,
    },
    Pending {
        selection_id: u64,
        task: String,
        since: f64,
    },
    Busy {
        selection_id: u64,
        task: String,
        since: f64,
    },
}

struct FrameEntry {
    frame: FrameRef,
    image: Option<Image>,
    detections: Option<Detections>,
}

struct Waiting {
    fixation: Fixation,
    arrived: f64,
}

pub struct GazeCursor {
    cfg: CursorConfig,
    catalog: Catalog,
    frames: VecDeque<FrameEntry>,
    waiting: VecDeque<Waiting>,
    run: Option<Run>,
    /// Pictogram last selected; not selectable again until the gaze leaves it.
    disarmed: Option<String>,
    state: State,
    next_id: u64,
    /// Selections the user was told are over (cancelled, timed out): their
    /// goals are cancelled if they turn up.
    abandoned: BTreeSet<u64>,
    /// End (Pupil clock) of the first fixation datum this cursor saw: a
    /// dwell counts from here at the earliest. A cursor started (or swapped
    /// in) while the user was already looking somewhere is idle, never
    /// half-way through a selection it did not see begin.
    seen_from: Option<f64>,
    supervision: Supervision,
    /// When the last heartbeat went out.
    beat_at: f64,
    /// The running selection, and since when the arm's states have named
    /// no goal or another one.
    arm_elsewhere: Option<(u64, f64)>,
    /// Logged, counted drops.
    pub drops: crate::component::Drops,
}

impl GazeCursor {
    /// Refuses a configuration it cannot run by, naming the setting.
    pub fn new(cfg: CursorConfig, catalog: Catalog) -> Result<Self, crate::settings::SettingError> {
        cfg.validate()?;
        let next_id = cfg.first_selection_id.max(1);
        Ok(Self {
            cfg,
            catalog,
            frames: VecDeque::new(),
            waiting: VecDeque::new(),
            run: None,
            disarmed: None,
            state: State::Idle,
            next_id,
            abandoned: BTreeSet::new(),
            seen_from: None,
            supervision: Supervision::default(),
            beat_at: f64::NEG_INFINITY,
            arm_elsewhere: None,
            drops: Default::default(),
        })
    }

    pub fn config(&self) -> &CursorConfig {
        &self.cfg
    }

    /// idle, awaiting-confirmation, awaiting-secondary, pending or busy
    /// (for the live view).
    pub fn state_name(&self) -> &'static str {
        match self.state {
            State::Idle => "idle",
            State::AwaitingConfirmation { .. } => "awaiting-confirmation",
            State::AwaitingSecondary { .. } => "awaiting-secondary",
            State::Pending { .. } => "pending",
            State::Busy { .. } => "busy",
        }
    }

    fn drop(&mut self, kind: &'static str, detail: String) {
        self.drops.record(kind, detail);
    }

    fn entry(&mut self, frame: &FrameRef) -> &mut FrameEntry {
        let pos = self.frames.iter().position(|e| e.frame.camera_id == frame.camera_id && e.frame.frame_index == frame.frame_index);
        match pos {
            Some(i) => &mut self.frames[i],
            None => {
                if self.frames.len() >= self.cfg.frame_buffer {
                    self.frames.pop_front();
                }
                self.frames.push_back(FrameEntry { frame: frame.clone(), image: None, detections: None });
                self.frames.back_mut().expect("just pushed")
            }
        }
    }

    pub fn on_world_image(&mut self, image: Image, now: f64) -> Vec<Output> {
        if let Err(e) = image.validate() {
            self.drop("invalid-image", e.to_string());
            return Vec::new();
        }
        self.supervision.heard(Part::EyeTracker, now, self.cfg.stop_path_timeout_s);
        let frame = image.frame.clone();
        self.entry(&frame).image = Some(image);
        self.process(now)
    }

    pub fn on_detections(&mut self, d: Detections, now: f64) -> Vec<Output> {
        let finite = d.boxes.iter().all(|b| [b.x, b.y, b.width, b.height].iter().all(|v| v.is_finite()) && b.width >= 0.0 && b.height >= 0.0);
        if !finite || d.image_width == 0 || d.image_height == 0 {
            self.drop("invalid-detections", format!("frame {}: non-finite box or empty image size", d.frame.frame_index));
            return Vec::new();
        }
        self.supervision.heard(Part::PictogramDetector, now, self.cfg.stop_path_timeout_s);
        let frame = d.frame.clone();
        let e = self.entry(&frame);
        if let Some(img) = &e.image
            && (img.width, img.height) != (d.image_width, d.image_height)
        {
            let detail = format!("detections for {}x{} on a {}x{} frame", d.image_width, d.image_height, img.width, img.height);
            self.drop("detections-size-mismatch", detail);
            return Vec::new();
        }
        e.detections = Some(d);
        self.process(now)
    }

    pub fn on_fixation(&mut self, f: Fixation, now: f64) -> Vec<Output> {
        let finite = [f.timestamp, f.host_timestamp, f.norm_x, f.norm_y, f.duration_ms, f.confidence].iter().all(|v| v.is_finite());
        if !finite || f.duration_ms < 0.0 {
            self.drop("invalid-fixation", format!("fixation {}: non-finite field", f.id));
            return Vec::new();
        }
        if f.confidence < self.cfg.min_confidence {
            self.drop("low-confidence", format!("fixation {}: {:.2}", f.id, f.confidence));
            return Vec::new();
        }
        self.waiting.push_back(Waiting { fixation: f, arrived: now });
        self.process(now)
    }

    /// One gaze datum: only its confidence is used (eyes shut).
    pub fn on_gaze(&mut self, g: &Gaze, now: f64) -> Vec<Output> {
        if !g.confidence.is_finite() {
            self.drop("invalid-gaze", format!("gaze confidence {}", g.confidence));
            return Vec::new();
        }
        self.supervision.on_gaze(g.confidence, self.cfg.min_confidence, now);
        if g.confidence >= self.cfg.min_confidence && g.norm_x.is_finite() && g.norm_y.is_finite() {
            let away_s = self.cfg.confirm_away_s;
            let tol = self.cfg.hit_tolerance_px;
            if let State::AwaitingConfirmation { first, left_at, off_since, frame_size: (w, h), .. } = &mut self.state
                && let Target::Pictogram { bbox, .. } = &first.target
            {
                let (x, y) = norm_to_px(g.norm_x, g.norm_y, *w, *h);
                if inside(bbox, x, y, tol) {
                    *off_since = None;
                } else {
                    let since = *off_since.get_or_insert(g.timestamp);
                    if left_at.is_none() && g.timestamp - since >= away_s {
                        *left_at = Some(since);
                    }
                }
            }
        }
        Vec::new()
    }
}

#[cfg(test)]
mod tests;
