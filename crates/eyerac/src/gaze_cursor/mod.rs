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

use std::collections::{BTreeMap, BTreeSet, VecDeque};

use crate::catalog::{Action, Catalog, Task};
use crate::schema::{
    ArmState, BoundingBox, CANCEL_ALL, Cue, CueKind, Detections, Fixation, FrameRef, Gaze, GoalCancel, GoalState, GoalStatus, Heartbeat, Image, MatchResult, Selection, encoding, goal_id_for,
    selection_of_goal,
};

mod config;
mod geometry;
mod safety;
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
    /// Logged, counted drops by kind.
    pub drops: BTreeMap<&'static str, u64>,
    pub last_drop: Option<String>,
}

impl GazeCursor {
    pub fn new(cfg: CursorConfig, catalog: Catalog) -> Result<Self, String> {
        let confirm = cfg.confirm_dwell_s > 0.0 && cfg.confirm_window_s > cfg.confirm_dwell_s && cfg.confirm_away_s > 0.0 && cfg.confirm_max_away_s > cfg.confirm_away_s;
        let timeouts = confirm && cfg.answer_timeout_s > 0.0 && cfg.busy_timeout_s > 0.0 && cfg.stop_path_timeout_s > 0.0 && cfg.eyes_closed_stop_s >= 0.0 && cfg.arm_lost_goal_s > 0.0;
        if !(cfg.dwell_s > 0.0 && cfg.cutout_scale >= 0.0 && cfg.hit_tolerance_px >= 0.0 && cfg.frame_buffer > 0 && cfg.cutout_at > 0.0 && cfg.cutout_at <= 1.0 && timeouts) {
            return Err(format!("invalid gaze-cursor configuration {cfg:?}"));
        }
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
            drops: BTreeMap::new(),
            last_drop: None,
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
        *self.drops.entry(kind).or_default() += 1;
        self.last_drop = Some(format!("{kind}: {detail}"));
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

    /// Pairs waiting fixations with detection frames; each fixation waits
    /// until a frame at or after its end has detections and its image (the
    /// detector lags the eye tracker), or until it is too old.
    fn process(&mut self, now: f64) -> Vec<Output> {
        let mut out = Vec::new();
        while let Some(w) = self.waiting.front() {
            let f = &w.fixation;
            let end = f.timestamp + f.duration_ms / 1000.0;
            let host_end = f.host_timestamp + f.duration_ms / 1000.0;
            if now - host_end > self.cfg.max_fixation_age_s {
                let w = self.waiting.pop_front().expect("front");
                self.drop("stale-fixation", format!("fixation {} ended {:.2} s ago", w.fixation.id, now - host_end));
                continue;
            }
            // A frame counts once it has both halves: detections may come
            // before their image (a detector faster than the image path).
            let complete = |e: &&FrameEntry| e.detections.is_some() && e.image.is_some();
            let newest = self.frames.iter().filter(complete).map(|e| e.frame.timestamp).fold(f64::NEG_INFINITY, f64::max);
            if newest < end && now - w.arrived < self.cfg.max_fixation_age_s {
                break; // its frame's detections are not here yet
            }
            let w = self.waiting.pop_front().expect("front");
            let best = self
                .frames
                .iter()
                .filter(complete)
                .min_by(|a, b| (a.frame.timestamp - end).abs().total_cmp(&(b.frame.timestamp - end).abs()))
                .filter(|e| (e.frame.timestamp - end).abs() <= self.cfg.max_pair_gap_s)
                .map(|e| (e.frame.frame_index, hit_test(e.detections.as_ref().expect("filtered"), &w.fixation, self.cfg.hit_tolerance_px)));
            match best {
                Some((frame_index, target)) => out.extend(self.observe(&w.fixation, frame_index, target, now)),
                None => self.drop("no-frame-near-fixation", format!("fixation {} at {end:.3}", w.fixation.id)),
            }
        }
        out
    }

    fn observe(&mut self, f: &Fixation, frame_index: u64, target: Target, now: f64) -> Vec<Output> {
        // Leaving the last selected pictogram re-arms it.
        if let Some(d) = &self.disarmed
            && !matches!(&target, Target::Pictogram { task, .. } if task == d)
        {
            self.disarmed = None;
        }
        let end = f.timestamp + f.duration_ms / 1000.0;
        let seen_from = *self.seen_from.get_or_insert(end);
        match &mut self.run {
            Some(r) if r.fixation_id == f.id && r.target.same_as(&target) => {
                r.end = r.end.max(end);
                r.target = target;
                r.frame_index = frame_index;
            }
            _ => self.run = Some(Run { fixation_id: f.id, target, start: f.timestamp.max(seen_from), end, frame_index, fired: false, taken: None }),
        }
        let mut out = Vec::new();
        let r = self.run.as_ref().expect("set above");
        if !r.fired && r.taken.is_none() && r.end - r.start >= self.cfg.cutout_at * self.cfg.dwell_s && self.would_select(r, f) {
            // Taken now, the selection carries this cutout; sent ahead so
            // the matcher can describe it while the dwell runs on.
            if let Ok(t) = self.cut(r) {
                if self.cfg.cutout_at < 1.0 {
                    out.push(Output::CutoutAhead(t.cutout.clone()));
                }
                self.run.as_mut().expect("set above").taken = Some(t);
            }
        }
        if let Some(confirmed) = self.look_again(f, now) {
            out.extend(confirmed);
            return out;
        }
        let r = self.run.as_ref().expect("set above");
        if r.fired || r.end - r.start < self.cfg.dwell_s {
            return out;
        }
        if let Target::Pictogram { task, .. } = &r.target
            && self.disarmed.as_deref() == Some(task.as_str())
        {
            return out;
        }
        let r = r.clone();
        self.run.as_mut().expect("set").fired = true;
        out.extend(self.fire(&r, f, now));
        out
    }

    /// While a dwell awaits its confirmation: the current run off that card
    /// marks that the gaze left it (None: the run goes on as any other); on
    /// another card, the user is looking across the cards, not confirming:
    /// not confirmed (that card's own dwell may name its task). On the card,
    /// Some — nothing yet while it is still the first look, not confirmed
    /// when the look back began more than `confirm_max_away_s` after the
    /// gaze left, or the selection once it has dwelt `confirm_dwell_s`.
    fn look_again(&mut self, f: &Fixation, now: f64) -> Option<Vec<Output>> {
        let State::AwaitingConfirmation { task, first, left_at, .. } = &mut self.state else { return None };
        let r = self.run.as_ref()?;
        if !first.target.same_as(&r.target) {
            if matches!(r.target, Target::Pictogram { .. }) {
                let task = task.name.clone();
                self.state = State::Idle;
                return Some(vec![self.cue(CueKind::Timeout, &task, &format!("{task} — not confirmed"), 0, now)]);
            }
            left_at.get_or_insert(r.start);
            return None;
        }
        let Some(left) = *left_at else { return Some(Vec::new()) };
        if r.start - left > self.cfg.confirm_max_away_s {
            let task = task.name.clone();
            self.state = State::Idle;
            return Some(vec![self.cue(CueKind::Timeout, &task, &format!("{task} — not confirmed"), 0, now)]);
        }
        if r.fired || r.end - r.start < self.cfg.confirm_dwell_s {
            return Some(Vec::new());
        }
        let (start, end, fixation_id) = (r.start, r.end, r.fixation_id);
        self.run.as_mut().expect("checked").fired = true;
        let State::AwaitingConfirmation { task, first, .. } = std::mem::replace(&mut self.state, State::Idle) else { unreachable!("matched above") };
        self.disarmed = Some(task.name.clone());
        // The first look's cutout (described ahead already), the look
        // back's timing: the decision is the confirmation.
        let confirmed = Run { start, end, fixation_id, ..*first };
        Some(self.select_primary(*task, &confirmed, f, now))
    }

    /// Enters `AwaitingConfirmation` for run `r`'s card, its cutout taken now
    /// (its frame may leave the buffer before the look back comes).
    fn await_confirmation(&mut self, task: Task, r: &Run, now: f64) -> Vec<Output> {
        let Some(taken) = self.primary_cutout(r) else { return Vec::new() };
        let frame_size = self.frame_entry(r.frame_index).and_then(|e| e.detections.as_ref()).map_or((taken.cutout.width, taken.cutout.height), |d| (d.image_width, d.image_height));
        let first = Run { taken: Some(taken), ..r.clone() };
        let cue = self.cue(CueKind::Confirm, &task.name, &format!("{} — look again to confirm", task.cue), 0, now);
        self.state = State::AwaitingConfirmation { task: Box::new(task), first: Box::new(first), deadline: now + self.cfg.confirm_window_s, left_at: None, off_since: None, frame_size };
        vec![cue]
    }

    /// Whether run `r`, once its dwell completes, makes a selection (the
    /// primary object's or the secondary's) rather than nothing, a stop or
    /// a drop: only then is its cutout taken ahead.
    fn would_select(&self, r: &Run, f: &Fixation) -> bool {
        let action = match &r.target {
            Target::Pictogram { task, .. } if self.disarmed.as_deref() == Some(task.as_str()) => return false,
            Target::Pictogram { task, .. } => match self.catalog.task(task) {
                Some(t) => Some(t.action),
                None => return false,
            },
            Target::Point { .. } => None,
        };
        match &self.state {
            State::Idle => action == Some(Action::Task),
            // Another card ends the wait (not confirmed) and may name its own
            // task; the look back at the awaiting card selects with the
            // cutout already taken.
            State::AwaitingConfirmation { first, .. } => action == Some(Action::Task) && !first.target.same_as(&r.target),
            State::AwaitingSecondary { draft, .. } => f.id != draft.fixation_id && action != Some(Action::Cancel),
            State::Pending { .. } | State::Busy { .. } => false,
        }
    }

    /// The cutout run `r` selects, from the frame it was last paired with:
    /// around the pictogram, grown by `cutout_scale`; around a point (a
    /// secondary object without a pictogram), a square of
    /// `secondary_cutout_share` of the image height.
    fn cut(&self, r: &Run) -> Result<Taken, NoCutout> {
        let image = self.frame_entry(r.frame_index).and_then(|e| e.image.as_ref()).ok_or(NoCutout::NoImage)?;
        let ((x0, y0, x1, y1), pictogram) = match &r.target {
            Target::Pictogram { bbox, .. } => (cutout_bounds(bbox, self.cfg.cutout_scale), Some(bbox.clone())),
            Target::Point { x, y } => {
                let half = (self.cfg.secondary_cutout_share * image.height as f64 / 2.0) as f32;
                ((*x as f32 - half, *y as f32 - half, *x as f32 + half, *y as f32 + half), None)
            }
        };
        let (cutout, x, y) = crop(image, x0, y0, x1, y1).ok_or(NoCutout::Empty)?;
        Ok(Taken { cutout, x, y, pictogram })
    }

    /// The run's cutout: the one taken during its dwell, else one taken now.
    fn cutout_of(&self, r: &Run) -> Result<Taken, NoCutout> {
        r.taken.clone().map_or_else(|| self.cut(r), Ok)
    }

    fn cue(&self, kind: CueKind, task: &str, text: &str, selection_id: u64, now: f64) -> Output {
        Output::Cue(Cue { kind, task: task.into(), text: text.into(), selection_id, timestamp: now })
    }

    fn fire(&mut self, r: &Run, f: &Fixation, now: f64) -> Vec<Output> {
        let task = match &r.target {
            Target::Pictogram { task, .. } => match self.catalog.task(task) {
                Some(t) => Some(t.clone()),
                None => {
                    self.drop("unknown-pictogram", format!("class {task:?} is not in the catalog"));
                    return Vec::new();
                }
            },
            Target::Point { .. } => None,
        };
        if let Some(t) = &task {
            self.disarmed = Some(t.name.clone());
        }
        let is_stop = task.as_ref().is_some_and(|t| t.action == Action::Cancel);
        match std::mem::replace(&mut self.state, State::Idle) {
            State::Idle => match task {
                Some(t) if t.action == Action::Task && self.cfg.selection_rule == SelectionRule::LookAgain => self.await_confirmation(t, r, now),
                Some(t) if t.action == Action::Task => self.select_primary(t, r, f, now),
                // Nothing of ours runs, but this cursor may have been restarted
                // while a goal ran: a stop never does nothing.
                Some(_) => vec![self.cancel_all("stop pictogram, no task known", now), self.cue(CueKind::Cancelled, "stop", "stopped", 0, now)],
                None => Vec::new(), // a plain look at a point
            },
            // Only a bare point's dwell comes here: a fixation on any card
            // has already confirmed the wait or ended it (`look_again`), and
            // the stop card's dwell then acts as when idle.
            waiting @ State::AwaitingConfirmation { .. } => {
                self.state = waiting;
                Vec::new()
            }
            State::AwaitingSecondary { draft, deadline } => {
                if is_stop {
                    return vec![self.cancel_all("stop pictogram", now), self.cue(CueKind::Cancelled, &draft.task.name, "cancelled", 0, now)];
                }
                if f.id == draft.fixation_id {
                    self.state = State::AwaitingSecondary { draft, deadline };
                    return Vec::new();
                }
                self.select_secondary(*draft, r, now)
            }
            State::Pending { selection_id, task: name, since } => {
                if !is_stop {
                    self.state = State::Pending { selection_id, task: name, since };
                    return Vec::new();
                }
                self.abandoned.insert(selection_id);
                vec![self.cancel(selection_id, now), self.cue(CueKind::Cancelled, &name, "cancelled", selection_id, now)]
            }
            State::Busy { selection_id, task: name, since } => {
                let out = if is_stop {
                    self.abandoned.insert(selection_id);
                    vec![self.cancel(selection_id, now), self.cue(CueKind::Cancelled, &name, "cancelled", selection_id, now)]
                } else {
                    Vec::new()
                };
                // Busy until the robot says it is done, cancelled or not.
                self.state = State::Busy { selection_id, task: name, since };
                out
            }
        }
    }

    fn cancel(&self, selection_id: u64, now: f64) -> Output {
        self.cancel_goal(&goal_id_for(selection_id), "stop pictogram", now)
    }

    fn cancel_goal(&self, goal_id: &str, reason: &str, now: f64) -> Output {
        Output::Cancel(GoalCancel { goal_id: goal_id.into(), reason: reason.into(), timestamp: now })
    }

    /// Cancels whatever goal runs ([`CANCEL_ALL`]).
    fn cancel_all(&self, reason: &str, now: f64) -> Output {
        self.cancel_goal(CANCEL_ALL, reason, now)
    }

    fn frame_entry(&self, frame_index: u64) -> Option<&FrameEntry> {
        self.frames.iter().find(|e| e.frame.frame_index == frame_index)
    }

    /// The cutout around run `r`'s pictogram; None for a point (no primary
    /// object) or where none can be cut (counted).
    fn primary_cutout(&mut self, r: &Run) -> Option<Taken> {
        match self.cutout_of(r) {
            Ok(t) if t.pictogram.is_some() => Some(t),
            Ok(_) => None,
            Err(NoCutout::NoImage) => {
                self.drop("no-image-for-frame", format!("frame {} has detections but its image is gone", r.frame_index));
                None
            }
            Err(NoCutout::Empty) => {
                self.drop("empty-cutout", format!("pictogram box {:?} outside the frame", r.target));
                None
            }
        }
    }

    fn select_primary(&mut self, task: Task, r: &Run, f: &Fixation, now: f64) -> Vec<Output> {
        let Some(Taken { pictogram: Some(bbox), cutout, x: cx, y: cy }) = self.primary_cutout(r) else { return Vec::new() };
        let id = self.next_id;
        self.next_id += 1;
        let selection = Selection {
            selection_id: id,
            task: task.name.clone(),
            allowed_classes: task.objects.clone(),
            pictogram: bbox,
            cutout,
            cutout_x: cx,
            cutout_y: cy,
            fixation_id: f.id,
            dwell_ms: (r.end - r.start) * 1000.0,
            dwell_end_host: r.end + (f.host_timestamp - f.timestamp),
            deadline_host: now + self.cfg.answer_timeout_s,
            secondary_classes: task.secondary.as_ref().map(|s| s.objects.clone()).unwrap_or_default(),
            secondary_cutout: None,
            producer: String::new(), // the operator names itself
        };
        match task.secondary.clone() {
            Some(sec) => {
                let cue = self.cue(CueKind::Selected, &task.name, &format!("{} — {}", task.cue, sec.cue), id, now);
                let deadline = now + sec.timeout_s;
                self.state = State::AwaitingSecondary { draft: Box::new(Draft { task, selection, fixation_id: f.id }), deadline };
                vec![cue]
            }
            None => {
                let cue = self.cue(CueKind::Selected, &task.name, &task.cue, id, now);
                self.state = State::Pending { selection_id: id, task: task.name, since: now };
                vec![cue, Output::Selection(selection)]
            }
        }
    }

    fn select_secondary(&mut self, draft: Draft, r: &Run, now: f64) -> Vec<Output> {
        let id = draft.selection.selection_id;
        let cutout = match self.cutout_of(r) {
            Ok(t) => t.cutout,
            Err(NoCutout::NoImage) => {
                self.drop("no-image-for-frame", format!("frame {} has detections but its image is gone", r.frame_index));
                self.state = State::Idle;
                return vec![self.cue(CueKind::Rejected, &draft.task.name, "no view of the second object, look again", id, now)];
            }
            Err(NoCutout::Empty) => {
                self.state = State::Idle;
                return vec![self.cue(CueKind::Rejected, &draft.task.name, "the second object is out of view, look again", id, now)];
            }
        };
        let mut sel = draft.selection;
        sel.secondary_cutout = Some(cutout);
        sel.deadline_host = now + self.cfg.answer_timeout_s;
        self.state = State::Pending { selection_id: id, task: draft.task.name.clone(), since: now };
        vec![self.cue(CueKind::SecondarySelected, &draft.task.name, &draft.task.cue, id, now), Output::Selection(sel)]
    }

    pub fn on_match_result(&mut self, m: &MatchResult, now: f64) -> Vec<Output> {
        match &self.state {
            State::Pending { selection_id, task, .. } if *selection_id == m.selection_id => {
                if let Err(reason) = &m.object {
                    let (id, task) = (*selection_id, task.clone());
                    self.state = State::Idle;
                    return vec![self.cue(CueKind::Rejected, &task, &format!("no matching object, look again ({reason})"), id, now)];
                }
                Vec::new()
            }
            _ => Vec::new(),
        }
    }

    pub fn on_goal_status(&mut self, g: &GoalStatus, now: f64) -> Vec<Output> {
        let owned = match &self.state {
            State::Pending { selection_id, .. } | State::Busy { selection_id, .. } => selection_of_goal(&g.goal_id) == Some(*selection_id),
            _ => false,
        };
        let sel = selection_of_goal(&g.goal_id);
        if !owned && !sel.is_some_and(|s| self.abandoned.contains(&s)) {
            if g.status.is_terminal() {
                return Vec::new(); // over already (a cancel-all's answer, an earlier instance's goal)
            }
            // A goal this cursor did not start (an earlier instance's, before
            // a restart or swap, or another sender's) is running: the user
            // cannot stop what the cursor does not know, so it is stopped.
            self.drop("foreign-goal", format!("goal id {:?} is {} and not this cursor's: cancelled", g.goal_id, g.status.as_str()));
            return vec![self.cancel_goal(&g.goal_id, "not started by this gaze cursor", now), self.cue(CueKind::Cancelled, "", "stopped a task this system did not start", 0, now)];
        }
        let Some(sel) = sel else { return Vec::new() };
        if self.abandoned.contains(&sel) {
            // The user was told this selection is over: never let it run.
            if g.status.is_terminal() {
                self.abandoned.remove(&sel);
                if let State::Busy { selection_id, task, .. } = &self.state
                    && *selection_id == sel
                {
                    let task = task.clone();
                    self.state = State::Idle;
                    return vec![self.cue(CueKind::RobotDone, &task, "stopped", sel, now)];
                }
                return Vec::new();
            }
            return vec![self.cancel(sel, now)];
        }
        match (&self.state, g.status) {
            (State::Pending { selection_id, task, .. }, GoalState::Accepted | GoalState::Executing) if *selection_id == sel => {
                let task = task.clone();
                self.state = State::Busy { selection_id: sel, task: task.clone(), since: now };
                vec![self.cue(CueKind::Sent, &task, &format!("{task} — sent"), sel, now)]
            }
            (State::Pending { selection_id, task, .. }, s) if *selection_id == sel && s.is_terminal() => {
                let task = task.clone();
                self.state = State::Idle;
                vec![self.cue(CueKind::Rejected, &task, &format!("the robot cannot do it ({})", g.message), sel, now)]
            }
            (State::Busy { selection_id, task, .. }, s) if *selection_id == sel && s.is_terminal() => {
                let task = task.clone();
                self.state = State::Idle;
                vec![self.cue(CueKind::RobotDone, &task, s.as_str(), sel, now)]
            }
            _ => Vec::new(),
        }
    }

    /// Timeouts, the stop path and the heartbeat; call at least every
    /// [`HEARTBEAT_PERIOD_S`] (the operator does on every event and tick).
    pub fn tick(&mut self, now: f64) -> Vec<Output> {
        let mut out = self.process(now);
        out.extend(self.supervise(now));
        match &self.state {
            State::AwaitingConfirmation { task, deadline, .. } if now >= *deadline => {
                let task = task.name.clone();
                self.state = State::Idle;
                out.push(self.cue(CueKind::Timeout, &task, &format!("{task} — not confirmed"), 0, now));
            }
            State::AwaitingSecondary { draft, deadline } if now >= *deadline => {
                let (task, id) = (draft.task.name.clone(), draft.selection.selection_id);
                self.state = State::Idle;
                out.push(self.cue(CueKind::Timeout, &task, "no second object, look again", id, now));
            }
            State::Pending { selection_id, task, since } if now - since >= self.cfg.answer_timeout_s => {
                let (task, id) = (task.clone(), *selection_id);
                out.extend(self.give_up(id, &task, "no answer in time", CueKind::Rejected, "no answer, look again", now));
            }
            State::Busy { selection_id, task, since } if now - since >= self.cfg.busy_timeout_s => {
                let (task, id) = (task.clone(), *selection_id);
                out.extend(self.give_up(id, &task, "the robot did not report the task done in time", CueKind::Timeout, "the robot is not answering, task stopped", now));
            }
            _ => {}
        }
        out
    }
}

#[cfg(test)]
mod tests;
