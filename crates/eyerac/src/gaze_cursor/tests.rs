//! Scripted fixation sequences against the gaze cursor, at Pupil's rates.

use arrow_buffer::Buffer;
use proptest::prelude::*;

use super::*;
use crate::schema::{BoundingBox, Detections, Fixation, FrameRef, GoalState, GoalStatus, Image, MatchResult};

fn catalog() -> Catalog {
    Catalog::load(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../config/tasks.yml")).unwrap()
}

/// A world frame with its pictogram detections, and the fixations a
/// script produces: Pupil's online detector re-emits one id each frame
/// (timestamp = window start moving on, duration ≈ its minimum).
struct Sim {
    cursor: GazeCursor,
    w: u32,
    h: u32,
    frame: u64,
    /// Pupil clock = host clock − 1000 (the source's offset).
    t: f64,
    boxes: Vec<BoundingBox>,
    /// Detector lag, frames: detections arrive this many frames after the image.
    lag: usize,
    pending: VecDeque<Detections>,
    /// Image lag, frames: images arrive this many frames after their frame
    /// (a detector faster than the image path, e.g. the simulated one).
    image_lag: usize,
    pending_images: VecDeque<Image>,
    out: Vec<Output>,
}

const FPS: f64 = 30.0;

impl Sim {
    fn new(w: u32, h: u32, boxes: Vec<(&str, [f32; 4])>) -> Self {
        let boxes = boxes.into_iter().map(|(l, b)| BoundingBox { x: b[0], y: b[1], width: b[2], height: b[3], confidence: 0.9, label: l.into() }).collect();
        Self {
            cursor: GazeCursor::new(CursorConfig::default(), catalog()).unwrap(),
            w,
            h,
            frame: 0,
            t: 100.0,
            boxes,
            lag: 2,
            pending: VecDeque::new(),
            image_lag: 0,
            pending_images: VecDeque::new(),
            out: Vec::new(),
        }
    }
    fn now(&self) -> f64 {
        self.t + 1000.0
    }
    fn image(&self) -> Image {
        let n = (self.w * self.h * 3) as usize;
        let data: Vec<u8> = (0..n).map(|i| (i % 251) as u8).collect();
        Image { width: self.w, height: self.h, encoding: "bgr8".into(), data: Buffer::from_vec(data), frame: self.frame_ref() }
    }
    fn frame_ref(&self) -> FrameRef {
        FrameRef { camera_id: "world".into(), frame_index: self.frame, timestamp: self.t, host_timestamp: self.now() }
    }
    /// One world frame: image, lagged detections, and the fixation datum (if any).
    fn step(&mut self, fixation: Option<(u64, f64, f64, f64)>) {
        let now = self.now();
        self.pending_images.push_back(self.image());
        if self.pending_images.len() > self.image_lag {
            let img = self.pending_images.pop_front().unwrap();
            let o = self.cursor.on_world_image(img, now);
            self.out.extend(o);
        }
        self.pending.push_back(Detections {
            boxes: self.boxes.clone(),
            class_ids: (0..self.boxes.len() as u32).collect(),
            frame: self.frame_ref(),
            image_width: self.w,
            image_height: self.h,
            model: "test".into(),
        });
        if self.pending.len() > self.lag {
            let d = self.pending.pop_front().unwrap();
            let o = self.cursor.on_detections(d, now);
            self.out.extend(o);
        }
        if let Some((id, x, y, start)) = fixation {
            let f = Fixation {
                id,
                timestamp: (self.t - 0.3).max(start),
                host_timestamp: (self.t - 0.3).max(start) + 1000.0,
                norm_x: x,
                norm_y: y,
                duration_ms: 300.0,
                dispersion_deg: 0.8,
                confidence: 0.95,
                method: "2d gaze".into(),
            };
            let o = self.cursor.on_fixation(f, now);
            self.out.extend(o);
        }
        let o = self.cursor.tick(now);
        self.out.extend(o);
        self.frame += 1;
        self.t += 1.0 / FPS;
    }
    /// Look at (x, y) normalized for `secs` with fixation id `id`.
    fn look(&mut self, id: u64, x: f64, y: f64, secs: f64) {
        let start = self.t;
        for _ in 0..(secs * FPS).round() as usize {
            self.step(Some((id, x, y, start)));
        }
    }
    fn selections(&self) -> Vec<&Selection> {
        self.out.iter().filter_map(|o| if let Output::Selection(s) = o { Some(s) } else { None }).collect()
    }
    fn cues(&self) -> Vec<CueKind> {
        self.out.iter().filter_map(|o| if let Output::Cue(c) = o { Some(c.kind) } else { None }).collect()
    }
    /// Where each cutout sent ahead stands in the output, and the cutout.
    fn ahead(&self) -> Vec<(usize, &Image)> {
        self.out.iter().enumerate().filter_map(|(i, o)| if let Output::CutoutAhead(c) = o { Some((i, c)) } else { None }).collect()
    }
    fn position_of_selection(&self, n: usize) -> usize {
        self.out.iter().enumerate().filter(|(_, o)| matches!(o, Output::Selection(_))).nth(n).expect("selection made").0
    }
    fn cancels(&self) -> usize {
        self.cancel_ids().len()
    }
    /// The goal id of every cancel sent, in order.
    fn cancel_ids(&self) -> Vec<String> {
        self.out.iter().filter_map(|o| if let Output::Cancel(c) = o { Some(c.goal_id.clone()) } else { None }).collect()
    }
    /// The goal id and time of every heartbeat sent, in order.
    fn heartbeats(&self) -> Vec<(String, f64)> {
        self.out.iter().filter_map(|o| if let Output::Heartbeat(h) = o { Some((h.goal_id.clone(), h.timestamp)) } else { None }).collect()
    }
    fn cue_texts(&self) -> Vec<String> {
        self.out.iter().filter_map(|o| if let Output::Cue(c) = o { Some(c.text.clone()) } else { None }).collect()
    }
    /// `secs` of clock with the cursor ticked every frame period and
    /// nothing arriving (the eye tracker gone).
    fn silence(&mut self, secs: f64) {
        for _ in 0..(secs * FPS).round() as usize {
            self.t += 1.0 / FPS;
            let o = self.cursor.tick(self.now());
            self.out.extend(o);
        }
    }
    /// `secs` of frames with every gaze datum at `confidence` (120 Hz).
    fn gaze_for(&mut self, secs: f64, confidence: f64) {
        self.gaze_at(secs, 0.5, 0.5, confidence);
    }
    /// `secs` of frames, gaze at (x, y) normalized and no fixation (a look
    /// too short for the fixation detector, or shut eyes).
    fn gaze_at(&mut self, secs: f64, x: f64, y: f64, confidence: f64) {
        for _ in 0..(secs * FPS).round() as usize {
            for k in 0..4 {
                let at = self.t + k as f64 / 120.0;
                let g = crate::schema::Gaze { topic: "gaze.2d.01.".into(), timestamp: at, host_timestamp: at + 1000.0, norm_x: x, norm_y: y, confidence };
                let o = self.cursor.on_gaze(&g, self.now());
                self.out.extend(o);
            }
            self.step(None);
        }
    }
    /// Frames past the start-up quiet, so faults are told (supervision).
    fn past_start_up(&mut self) {
        for _ in 0..((supervision::STARTUP_QUIET_S + 0.5) * FPS) as usize {
            self.step(None);
        }
    }
    /// A drink selection the robot is executing; its selection id.
    fn executing(&mut self) -> u64 {
        let (x, y) = centre(1280, 720, DRINK);
        self.look(1, x, y, 1.5);
        let id = self.selections()[0].selection_id;
        self.status(id, GoalState::Executing);
        id
    }
    fn status(&mut self, sel: u64, s: GoalState) {
        let now = self.now();
        let o = self.cursor.on_goal_status(&GoalStatus { goal_id: goal_id_for(sel), status: s, message: String::new(), timestamp: now }, now);
        self.out.extend(o);
    }
}

/// Normalized centre of a pixel box.
fn centre(w: u32, h: u32, b: [f32; 4]) -> (f64, f64) {
    ((b[0] + b[2] / 2.0) as f64 / w as f64, 1.0 - (b[1] + b[3] / 2.0) as f64 / h as f64)
}

const DRINK: [f32; 4] = [600.0, 300.0, 60.0, 60.0];
const STOP: [f32; 4] = [100.0, 100.0, 60.0, 60.0];

#[test]
fn exactly_one_selection_per_look() {
    let mut s = Sim::new(1280, 720, vec![("drink", DRINK)]);
    let (x, y) = centre(1280, 720, DRINK);
    s.look(1, x, y, 3.0); // three times the dwell: still one selection
    assert_eq!(s.selections().len(), 1);
    let sel = s.selections()[0].clone();
    assert_eq!((sel.task.as_str(), sel.allowed_classes.clone()), ("drink", vec!["cup".to_string()]));
    assert!(sel.dwell_ms >= 1000.0 && sel.dwell_ms < 1100.0, "{}", sel.dwell_ms);
    // The dwell's end on the host clock (Pupil + 1000 here): the run's end,
    // not when the selection went out. The cutout is from the frame paired
    // halfway through the dwell (within the pair gap), when it was taken.
    let halfway = sel.dwell_end_host - 1000.0 - sel.dwell_ms / 1000.0 + 0.5;
    assert!((halfway - sel.cutout.frame.timestamp).abs() <= 0.12, "{halfway} vs frame {}", sel.cutout.frame.timestamp);
    // Cutout: 2× the box on each side → 5× its size, from one frame.
    assert_eq!((sel.cutout.width, sel.cutout.height, sel.cutout_x, sel.cutout_y), (300, 300, 480, 180));
    assert!(sel.cutout.frame.frame_index < s.frame);
    assert_eq!(s.cues(), [CueKind::Selected]);
    // The robot runs it and finishes; looking again selects again only after leaving.
    s.status(sel.selection_id, GoalState::Accepted);
    s.status(sel.selection_id, GoalState::Succeeded);
    s.look(2, x, y, 2.0);
    assert_eq!(s.selections().len(), 1, "same pictogram, gaze never left it");
    s.look(3, 0.1, 0.1, 0.5);
    s.look(4, x, y, 1.5);
    assert_eq!(s.selections().len(), 2, "after leaving, a new look selects");
    assert_eq!(s.cues(), [CueKind::Selected, CueKind::Sent, CueKind::RobotDone, CueKind::Selected]);
}

#[test]
fn the_cutout_is_taken_halfway_and_sent_ahead_of_its_selection() {
    let mut s = Sim::new(1280, 720, vec![("drink", DRINK), ("stop", STOP)]);
    let (x, y) = centre(1280, 720, DRINK);
    s.look(1, x, y, 1.5);
    let ahead = s.ahead();
    assert_eq!(ahead.len(), 1, "one cutout ahead per look");
    assert!(ahead[0].0 < s.position_of_selection(0), "ahead of the selection");
    let sel = s.selections()[0].clone();
    assert_eq!(ahead[0].1, &sel.cutout, "the selection carries the cutout sent ahead");
    // What selects nothing sends nothing ahead: the stop pictogram with no
    // task running, a look at a plain point, the same pictogram again
    // before the gaze left it.
    s.status(sel.selection_id, GoalState::Accepted);
    s.status(sel.selection_id, GoalState::Succeeded);
    let (sx, sy) = centre(1280, 720, STOP);
    s.look(2, sx, sy, 1.5);
    s.look(3, 0.1, 0.9, 1.5);
    assert_eq!(s.ahead().len(), 1);
    // A look that ends before its dwell completes: its cutout went ahead,
    // no selection follows (the matcher keeps only the newest few).
    s.look(4, x, y, 0.7);
    s.look(5, 0.1, 0.9, 0.5);
    assert_eq!((s.ahead().len(), s.selections().len()), (2, 1));
    // At 1: taken when the dwell completes, from a later frame; nothing ahead.
    let mut late = Sim::new(1280, 720, vec![("drink", DRINK)]);
    late.cursor = GazeCursor::new(CursorConfig { cutout_at: 1.0, ..CursorConfig::default() }, catalog()).unwrap();
    late.look(1, x, y, 1.5);
    assert!(late.ahead().is_empty());
    let at_end = late.selections()[0];
    assert_eq!((at_end.cutout.width, at_end.cutout.height), (sel.cutout.width, sel.cutout.height));
    assert!(at_end.cutout.frame.frame_index >= sel.cutout.frame.frame_index + 12, "{} vs {}", at_end.cutout.frame.frame_index, sel.cutout.frame.frame_index);
}

#[test]
fn a_cursor_started_mid_look_is_idle_and_needs_a_whole_dwell() {
    // A swapped-in (or restarted) cursor meets a fixation that began 0.9 s
    // ago, whose first datum already spans 0.3 s (Pupil's window): it did
    // not see that begin, so it counts the dwell from its first datum.
    let mut s = Sim::new(1280, 720, vec![("drink", DRINK)]);
    let (x, y) = centre(1280, 720, DRINK);
    let began = s.t - 0.9;
    for _ in 0..(0.85 * FPS) as usize {
        s.step(Some((7, x, y, began)));
    }
    assert!(s.selections().is_empty(), "0.85 s seen: no selection (the window before it does not count)");
    for _ in 0..(0.35 * FPS) as usize {
        s.step(Some((7, x, y, began)));
    }
    assert_eq!(s.selections().len(), 1, "a whole dwell seen: selected");
    assert!(s.selections()[0].dwell_ms < 1100.0, "dwell counted from what it saw: {}", s.selections()[0].dwell_ms);
}

#[test]
fn a_short_look_does_not_select() {
    let mut s = Sim::new(1280, 720, vec![("drink", DRINK)]);
    let (x, y) = centre(1280, 720, DRINK);
    s.look(1, x, y, 0.8);
    s.look(2, 0.1, 0.1, 0.5);
    s.look(3, x, y, 0.8);
    assert!(s.selections().is_empty());
}

#[test]
fn stale_fixations_never_select() {
    let mut s = Sim::new(1280, 720, vec![("drink", DRINK)]);
    let (x, y) = centre(1280, 720, DRINK);
    // Frames and detections flow; the fixations arrive 2 s late (a stalled link).
    for i in 0..60 {
        let now = s.now();
        s.step(None);
        let f = Fixation {
            id: 9,
            timestamp: s.t - 2.0 - 0.3,
            host_timestamp: now - 2.0 - 0.3,
            norm_x: x,
            norm_y: y,
            duration_ms: 300.0 + i as f64,
            dispersion_deg: 0.5,
            confidence: 0.95,
            method: "2d gaze".into(),
        };
        let o = s.cursor.on_fixation(f, now);
        s.out.extend(o);
    }
    assert!(s.selections().is_empty());
    assert_eq!(s.cursor.drops["stale-fixation"], 60);
}

#[test]
fn fixations_pair_with_their_own_frame_not_the_latest() {
    // The pictogram is visible on early frames only (it left the view): a
    // fixation from those frames still pairs with them, and a fixation after
    // it left never hits the ghost.
    let mut s = Sim::new(1280, 720, vec![("drink", DRINK)]);
    let (x, y) = centre(1280, 720, DRINK);
    s.look(1, x, y, 0.5);
    s.boxes.clear();
    s.look(1, x, y, 2.0);
    assert!(s.selections().is_empty(), "no selection once the pictogram is gone");
}

#[test]
fn detections_ahead_of_their_image_wait_for_it() {
    // The simulated detector (and any detector on the camera side) can be
    // faster than the image path: a dwell must complete on a frame whose
    // image is here, not be dropped for lack of one.
    let mut s = Sim::new(1280, 720, vec![("drink", DRINK)]);
    (s.lag, s.image_lag) = (0, 3);
    let (x, y) = centre(1280, 720, DRINK);
    s.look(1, x, y, 2.0);
    assert_eq!(s.selections().len(), 1, "drops: {:?}", s.cursor.drops);
    let sel = s.selections()[0];
    assert_eq!((sel.cutout.width, sel.cutout.height), (300, 300));
    assert!(sel.cutout.frame.frame_index + 3 <= s.frame, "a frame whose image had arrived");
    assert!(s.cursor.drops.is_empty(), "{:?}", s.cursor.drops);
}

#[test]
fn a_dwell_is_on_one_card_not_split_between_two_of_a_task() {
    // Two drink cards side by side (the same-pictogram case). One fixation
    // id drifts from the left card to the right one (Pupil's dispersion
    // bound is 3°, wider than the gap): the dwell starts again on the right
    // card, and the selection is that card's, with its own cutout.
    let right = [680.0, 300.0, 60.0, 60.0];
    let mut s = Sim::new(1280, 720, vec![("drink", DRINK), ("drink", right)]);
    let (lx, ly) = centre(1280, 720, DRINK);
    let (rx, ry) = centre(1280, 720, right);
    s.look(1, 0.1, 0.9, 0.5); // the cursor has seen the user before
    s.look(2, lx, ly, 0.7);
    s.look(2, rx, ry, 0.7);
    assert!(s.selections().is_empty(), "0.7 s on each card is no dwell on either");
    s.look(2, rx, ry, 0.7);
    let sels = s.selections();
    assert_eq!(sels.len(), 1);
    assert_eq!((sels[0].pictogram.x, sels[0].cutout_x), (680.0, 560), "the right card and its cutout");
    assert!(sels[0].dwell_ms < 1300.0, "counted from the right card: {}", sels[0].dwell_ms);
}

#[test]
fn pictogram_at_the_image_edge_gives_a_clamped_cutout() {
    let edge = [0.0, 690.0, 40.0, 30.0];
    let mut s = Sim::new(1280, 720, vec![("drink", edge)]);
    let (x, y) = centre(1280, 720, edge);
    s.look(1, x, y, 1.5);
    let sel = s.selections()[0];
    assert_eq!((sel.cutout_x, sel.cutout_y), (0, 630));
    assert_eq!((sel.cutout.width, sel.cutout.height), (120, 90));
    sel.cutout.validate().unwrap();
}

#[test]
fn fill_cup_takes_the_next_look_as_the_secondary_object() {
    let fill = [300.0, 300.0, 60.0, 60.0];
    let mut s = Sim::new(1280, 720, vec![("fill-cup", fill)]);
    let (x, y) = centre(1280, 720, fill);
    s.look(1, x, y, 1.5);
    assert!(s.selections().is_empty(), "waits for the cup");
    assert_eq!(s.cues(), [CueKind::Selected]);
    // The cup, without a pictogram, at 900×200 px.
    s.look(2, 900.0 / 1280.0, 1.0 - 200.0 / 720.0, 1.5);
    let sel = s.selections();
    assert_eq!(sel.len(), 1);
    let sec = sel[0].secondary_cutout.as_ref().expect("secondary cutout");
    assert_eq!(sel[0].secondary_classes, ["cup"]);
    assert_eq!((sec.width, sec.height), (216, 216), "0.3 of the height, square");
    // Both cutouts went ahead: the pictogram's, then the cup's.
    let ahead: Vec<&Image> = s.ahead().into_iter().map(|(_, c)| c).collect();
    assert_eq!(ahead, [&sel[0].cutout, sec]);
    assert_eq!(s.cues(), [CueKind::Selected, CueKind::SecondarySelected]);
}

#[test]
fn secondary_wait_times_out() {
    let fill = [300.0, 300.0, 60.0, 60.0];
    let mut s = Sim::new(1280, 720, vec![("fill-cup", fill)]);
    let (x, y) = centre(1280, 720, fill);
    s.look(1, x, y, 1.5);
    for _ in 0..(6.0 * FPS) as usize {
        s.step(None); // eyes closed / no fixation for longer than the 5 s timeout
    }
    assert_eq!(s.cues(), [CueKind::Selected, CueKind::Timeout]);
    assert!(s.selections().is_empty());
    assert_eq!(s.cursor.state_name(), "idle");
}

#[test]
fn robot_busy_only_stop_acts_and_it_cancels() {
    let mut s = Sim::new(1280, 720, vec![("drink", DRINK), ("stop", STOP)]);
    let (x, y) = centre(1280, 720, DRINK);
    let (sx, sy) = centre(1280, 720, STOP);
    s.look(1, x, y, 1.5);
    let id = s.selections()[0].selection_id;
    s.status(id, GoalState::Executing);
    s.look(2, 0.1, 0.9, 0.4);
    s.look(3, x, y, 1.5); // while busy: ignored
    assert_eq!(s.selections().len(), 1);
    s.look(4, sx, sy, 1.5);
    assert_eq!(s.cancel_ids(), [goal_id_for(id)], "the cancel names the running goal");
    assert_eq!(s.cues(), [CueKind::Selected, CueKind::Sent, CueKind::Cancelled]);
    assert_eq!(s.cursor.state_name(), "busy", "until the robot reports the cancel");
    s.status(id, GoalState::Canceled);
    assert_eq!(s.cursor.state_name(), "idle");
    assert_eq!(*s.cues().last().unwrap(), CueKind::RobotDone);
}

#[test]
fn rejection_and_silence_return_to_idle_and_late_goals_are_cancelled() {
    let mut s = Sim::new(1280, 720, vec![("drink", DRINK)]);
    let (x, y) = centre(1280, 720, DRINK);
    s.look(1, x, y, 1.5);
    let id = s.selections()[0].selection_id;
    let now = s.now();
    let m = MatchResult { selection_id: id, object: Err("no cup matched".into()), ..MatchResult::default() };
    let o = s.cursor.on_match_result(&m, now);
    s.out.extend(o);
    assert_eq!(s.cues(), [CueKind::Selected, CueKind::Rejected]);
    // Next selection gets no answer at all: abandoned after the timeout...
    s.look(2, 0.1, 0.1, 0.5);
    s.look(3, x, y, 1.5);
    let id2 = s.selections()[1].selection_id;
    for _ in 0..(16.0 * FPS) as usize {
        s.step(None);
    }
    assert_eq!(*s.cues().last().unwrap(), CueKind::Rejected);
    // ...its goal cancelled at once, should it be on its way...
    assert_eq!(s.cancel_ids(), [goal_id_for(id2)]);
    // ...and again if it shows up later: never run.
    s.status(id2, GoalState::Accepted);
    assert_eq!(s.cancel_ids(), [goal_id_for(id2), goal_id_for(id2)]);
    assert_eq!(s.cursor.state_name(), "idle");
}

#[test]
fn bad_input_is_dropped_and_counted() {
    let mut s = Sim::new(640, 480, vec![("drink", [10.0, 10.0, 30.0, 30.0])]);
    let now = s.now();
    let f = Fixation { norm_x: f64::NAN, confidence: 0.9, ..Fixation::default() };
    assert!(s.cursor.on_fixation(f, now).is_empty());
    let low = Fixation { confidence: 0.1, timestamp: 100.0, host_timestamp: now, ..Fixation::default() };
    assert!(s.cursor.on_fixation(low, now).is_empty());
    let d = Detections { image_width: 0, ..Detections::default() };
    assert!(s.cursor.on_detections(d, now).is_empty());
    let mut img = s.image();
    img.data = Buffer::from_vec(vec![0u8; 10]);
    assert!(s.cursor.on_world_image(img, now).is_empty());
    for k in ["invalid-fixation", "low-confidence", "invalid-detections", "invalid-image"] {
        assert_eq!(s.cursor.drops.get(k), Some(&1), "{k}: {:?}", s.cursor.drops);
    }
    // Detections sized for another resolution than their frame.
    s.step(None);
    let wrong = Detections { image_width: 1280, image_height: 720, frame: FrameRef { frame_index: 0, ..s.frame_ref() }, ..Detections::default() };
    assert!(s.cursor.on_detections(wrong, now).is_empty());
    assert_eq!(s.cursor.drops.get("detections-size-mismatch"), Some(&1));
}

#[test]
fn settings_override_defaults_and_bad_ones_are_named() {
    let c = CursorConfig::from_settings(|k| (k == "GAZE_DWELL_S").then(|| "0.8".to_string())).unwrap();
    assert_eq!(c.dwell_s, 0.8);
    assert_eq!(c.cutout_scale, CursorConfig::default().cutout_scale);
    let e = CursorConfig::from_settings(|k| (k == "GAZE_CUTOUT_SCALE").then(|| "two".to_string())).unwrap_err();
    assert_eq!(e.key, "GAZE_CUTOUT_SCALE", "{e}");
    let bad = CursorConfig { dwell_s: 0.0, ..CursorConfig::default() };
    assert_eq!(GazeCursor::new(bad, catalog()).err().map(|e| e.key), Some("GAZE_DWELL_S".into()));
    let c = CursorConfig::from_settings(|k| (k == "GAZE_CUTOUT_AT").then(|| "0.7".to_string())).unwrap();
    assert_eq!(c.cutout_at, 0.7);
    for at in [0.0, 1.5, -0.2] {
        assert_eq!(GazeCursor::new(CursorConfig { cutout_at: at, ..CursorConfig::default() }, catalog()).err().map(|e| e.key), Some("GAZE_CUTOUT_AT".into()), "{at}");
    }
}

proptest! {
    #[test]
    fn normalized_to_pixels_round_trips_at_any_resolution(nx in 0.0f64..1.0, ny in 0.0f64..1.0, w in 1u32..4000, h in 1u32..3000) {
        let (x, y) = norm_to_px(nx, ny, w, h);
        prop_assert!((0.0..=w as f64).contains(&x) && (0.0..=h as f64).contains(&y));
        prop_assert!((x / w as f64 - nx).abs() < 1e-12);
        prop_assert!((1.0 - y / h as f64 - ny).abs() < 1e-12);
        // Bottom-left origin: a larger norm_y is higher up the image.
        let (_, y2) = norm_to_px(nx, (ny + 0.1).min(1.0), w, h);
        prop_assert!(y2 <= y);
    }

    #[test]
    fn hit_test_agrees_with_the_box_at_any_resolution(
        w in 64u32..3000, h in 64u32..2000,
        bx in 0.0f64..0.9, by in 0.0f64..0.9, bw in 0.01f64..0.1, bh in 0.01f64..0.1,
        px in 0.0f64..1.0, py in 0.0f64..1.0, tol in 0.0f64..20.0,
    ) {
        let b = BoundingBox { x: (bx * w as f64) as f32, y: (by * h as f64) as f32, width: (bw * w as f64) as f32, height: (bh * h as f64) as f32, confidence: 1.0, label: "drink".into() };
        let d = Detections { boxes: vec![b.clone()], class_ids: vec![0], image_width: w, image_height: h, ..Detections::default() };
        let f = Fixation { norm_x: px, norm_y: py, ..Fixation::default() };
        let (x, y) = norm_to_px(px, py, w, h);
        let inside = x >= b.x as f64 - tol && x < (b.x + b.width) as f64 + tol && y >= b.y as f64 - tol && y < (b.y + b.height) as f64 + tol;
        let hit = matches!(hit_test(&d, &f, tol), Target::Pictogram { .. });
        prop_assert_eq!(hit, inside);
    }

    #[test]
    fn cutouts_stay_inside_the_image(w in 1u32..200, h in 1u32..200, x0 in -300.0f32..300.0, y0 in -300.0f32..300.0, dw in 0.0f32..400.0, dh in 0.0f32..400.0) {
        let img = Image { width: w, height: h, encoding: "mono8".into(), data: Buffer::from_vec(vec![7u8; (w * h) as usize]), frame: FrameRef::default() };
        if let Some((c, cx, cy)) = crop(&img, x0, y0, x0 + dw, y0 + dh) {
            prop_assert!(cx + c.width <= w && cy + c.height <= h && c.width > 0 && c.height > 0);
            prop_assert!(c.validate().is_ok());
        }
    }
}

#[test]
fn a_selection_carries_the_deadline_its_timeout_cancels_at() {
    let mut s = Sim::new(1280, 720, vec![("drink", DRINK)]);
    let (x, y) = centre(1280, 720, DRINK);
    s.look(1, x, y, 1.5);
    let sel = s.selections()[0].clone();
    assert!(s.cancel_ids().is_empty());
    // The timeout fires on the first tick at or past the deadline, not before.
    let mut cancelled_at = None;
    for _ in 0..(16.0 * FPS) as usize {
        let before = s.now();
        s.step(None);
        if cancelled_at.is_none() && s.cancels() == 1 {
            cancelled_at = Some(before);
        }
    }
    let t = cancelled_at.expect("cancelled at its timeout");
    assert!(t >= sel.deadline_host && t < sel.deadline_host + 2.0 / FPS, "cancelled at {t}, deadline {}", sel.deadline_host);
    assert!((sel.deadline_host - (sel.dwell_end_host + CursorConfig::default().answer_timeout_s)).abs() < 0.5);
}

#[test]
fn a_stop_look_with_no_task_known_cancels_whatever_runs() {
    // A cursor just restarted or swapped in is idle while the arm may still move.
    let mut s = Sim::new(1280, 720, vec![("stop", STOP)]);
    let (sx, sy) = centre(1280, 720, STOP);
    s.look(1, sx, sy, 1.5);
    assert_eq!(s.cancel_ids(), [CANCEL_ALL]);
    assert_eq!(s.cues(), [CueKind::Cancelled]);
    // The arm's answer to a cancel-all is no foreign goal to cancel again.
    let now = s.now();
    let o = s.cursor.on_goal_status(&GoalStatus { goal_id: CANCEL_ALL.into(), status: GoalState::Canceled, message: "nothing running".into(), timestamp: now }, now);
    assert!(o.is_empty(), "{o:?}");
}

#[test]
fn stop_while_pending_or_awaiting_the_second_object_cancels() {
    let mut s = Sim::new(1280, 720, vec![("drink", DRINK), ("stop", STOP)]);
    let (x, y) = centre(1280, 720, DRINK);
    let (sx, sy) = centre(1280, 720, STOP);
    s.look(1, x, y, 1.5);
    let id = s.selections()[0].selection_id;
    assert_eq!(s.cursor.state_name(), "pending");
    s.look(2, sx, sy, 1.5);
    assert_eq!(s.cancel_ids(), [goal_id_for(id)]);
    assert_eq!(s.cursor.state_name(), "idle");
    // A goal of it that arrives after the stop is cancelled again.
    s.status(id, GoalState::Accepted);
    assert_eq!(s.cancel_ids(), [goal_id_for(id), goal_id_for(id)]);

    let fill = [300.0, 300.0, 60.0, 60.0];
    let mut s = Sim::new(1280, 720, vec![("fill-cup", fill), ("stop", STOP)]);
    let (fx, fy) = centre(1280, 720, fill);
    s.look(1, fx, fy, 1.5);
    assert_eq!(s.cursor.state_name(), "awaiting-secondary");
    s.look(2, sx, sy, 1.5);
    assert_eq!(s.cancel_ids(), [CANCEL_ALL]);
    assert_eq!(s.cues(), [CueKind::Selected, CueKind::Cancelled]);
    assert_eq!(s.cursor.state_name(), "idle");
    assert!(s.selections().is_empty());
}

#[test]
fn a_goal_this_cursor_did_not_start_is_cancelled_and_the_user_told() {
    let mut s = Sim::new(1280, 720, vec![("drink", DRINK)]);
    // An earlier instance's goal, still executing after a restart.
    s.status(77, GoalState::Executing);
    assert_eq!(s.cancel_ids(), [goal_id_for(77)]);
    assert_eq!(s.cues(), [CueKind::Cancelled]);
    assert_eq!(s.cursor.drops.get("foreign-goal"), Some(&1));
    // Another sender's goal id of any form, too; terminal reports are left be.
    let now = s.now();
    let o = s.cursor.on_goal_status(&GoalStatus { goal_id: "teleop-3".into(), status: GoalState::Accepted, message: String::new(), timestamp: now }, now);
    s.out.extend(o);
    s.status(78, GoalState::Succeeded);
    assert_eq!(s.cancel_ids(), [goal_id_for(77), "teleop-3".to_string()]);
    // While busy with its own goal, a foreign one is still cancelled and its own runs on.
    let (x, y) = centre(1280, 720, DRINK);
    s.look(1, x, y, 1.5);
    let id = s.selections()[0].selection_id;
    s.status(id, GoalState::Executing);
    s.status(79, GoalState::Executing);
    assert_eq!(s.cancel_ids().last().unwrap(), &goal_id_for(79));
    assert_eq!(s.cursor.state_name(), "busy");
}

#[test]
fn a_robot_that_never_reports_done_does_not_lock_the_interface() {
    let mut s = Sim::new(1280, 720, vec![("drink", DRINK)]);
    s.cursor = GazeCursor::new(CursorConfig { busy_timeout_s: 3.0, ..CursorConfig::default() }, catalog()).unwrap();
    let (x, y) = centre(1280, 720, DRINK);
    s.look(1, x, y, 1.5);
    let id = s.selections()[0].selection_id;
    s.status(id, GoalState::Executing);
    for _ in 0..(2.5 * FPS) as usize {
        s.step(None);
    }
    assert_eq!(s.cursor.state_name(), "busy");
    for _ in 0..FPS as usize {
        s.step(None);
    }
    assert_eq!(s.cursor.state_name(), "idle");
    assert_eq!(s.cancel_ids(), [goal_id_for(id)]);
    assert_eq!(*s.cues().last().unwrap(), CueKind::Timeout);
    // Its late report is cancelled, not taken as the start of a new task.
    s.status(id, GoalState::Executing);
    assert_eq!(s.cancels(), 2);
}

#[test]
fn a_goal_that_may_run_gets_a_heartbeat_while_the_stop_path_lives_and_none_otherwise() {
    let mut s = Sim::new(1280, 720, vec![("drink", DRINK), ("stop", STOP)]);
    for _ in 0..30 {
        s.step(None);
    }
    assert!(s.heartbeats().is_empty(), "idle: nothing to keep going");
    let id = s.executing();
    for _ in 0..60 {
        s.step(None);
    }
    let beats = s.heartbeats();
    assert!(beats.iter().all(|(g, _)| *g == goal_id_for(id)));
    // From the selection on (pending too: the goal may reach the arm first),
    // never more than 0.1 s apart.
    let sel_at = s.selections()[0].deadline_host - s.cursor.config().answer_timeout_s;
    assert!(beats[0].1 - sel_at < 0.1, "first beat {:.3} s after the selection", beats[0].1 - sel_at);
    assert!(beats.windows(2).all(|w| w[1].1 - w[0].1 <= 0.1 + 1e-9));
    // Done: the beat stops.
    s.status(id, GoalState::Succeeded);
    let n = s.heartbeats().len();
    for _ in 0..30 {
        s.step(None);
    }
    assert_eq!(s.heartbeats().len(), n);
}

#[test]
fn losing_the_eye_tracker_while_a_task_runs_cancels_it_stops_the_beat_and_tells_the_user() {
    let mut s = Sim::new(1280, 720, vec![("drink", DRINK), ("stop", STOP)]);
    s.past_start_up();
    let id = s.executing();
    s.silence(0.9);
    assert_eq!(s.cancels(), 0, "0.9 s of silence is not yet a lost tracker");
    let beats = s.heartbeats().len();
    s.silence(0.3);
    assert_eq!(s.cancel_ids(), [goal_id_for(id)]);
    assert!(s.cue_texts().iter().any(|t| t == "eye tracker lost"), "{:?}", s.cue_texts());
    assert!(s.cue_texts().iter().any(|t| t == "eye tracker lost: task stopped"));
    assert_eq!(s.cursor.state_name(), "idle");
    s.silence(1.0);
    assert!(s.heartbeats().len() <= beats + 1, "no heartbeat once the stop path is lost");
    // The tracker comes back: the user hears it, once.
    for _ in 0..5 {
        s.step(None);
    }
    assert_eq!(s.cue_texts().iter().filter(|t| *t == "eye tracker back").count(), 1);
    assert_eq!(s.cues().iter().filter(|k| **k == CueKind::Fault).count(), 1);
}

#[test]
fn a_pictogram_detector_that_stops_answering_cancels_the_running_task() {
    let mut s = Sim::new(1280, 720, vec![("drink", DRINK), ("stop", STOP)]);
    let id = s.executing();
    // Frames go on; their detections never come.
    s.lag = usize::MAX;
    for _ in 0..(0.9 * FPS) as usize {
        s.step(None);
    }
    assert_eq!(s.cancels(), 0);
    for _ in 0..(0.3 * FPS) as usize {
        s.step(None);
    }
    assert_eq!(s.cancel_ids(), [goal_id_for(id)]);
    assert!(s.cue_texts().iter().any(|t| t == "pictogram detector not answering: task stopped"), "{:?}", s.cue_texts());
}

#[test]
fn eyes_shut_for_the_set_time_stop_a_running_task_and_blinks_do_not() {
    let mut s = Sim::new(1280, 720, vec![("drink", DRINK), ("stop", STOP)]);
    let id = s.executing();
    for _ in 0..5 {
        s.gaze_for(0.3, 0.05); // a blink
        s.gaze_for(0.5, 0.95);
    }
    assert_eq!(s.cancels(), 0, "blinks stop nothing");
    s.gaze_for(1.4, 0.05);
    assert_eq!(s.cancels(), 0);
    s.gaze_for(0.2, 0.05);
    assert_eq!(s.cancel_ids(), [goal_id_for(id)]);
    assert_eq!(s.cue_texts().last().map(String::as_str), Some("eyes closed: stopped"));
    // Still shut: no second stop. Opened, then shut while idle: a silent
    // cancel of whatever runs (this cursor may not know).
    s.gaze_for(2.0, 0.05);
    assert_eq!(s.cancels(), 1);
    let cues = s.cues().len();
    s.gaze_for(0.2, 0.95);
    s.gaze_for(1.6, 0.05);
    assert_eq!(s.cancel_ids()[1..], [CANCEL_ALL.to_string()]);
    assert_eq!(s.cues().len(), cues);
}

#[test]
fn a_silent_robot_camera_or_arm_is_told_to_the_user_and_an_arm_back_from_silence_ends_the_task() {
    let mut s = Sim::new(1280, 720, vec![("drink", DRINK), ("stop", STOP)]);
    s.past_start_up();
    let now = s.now();
    s.cursor.on_robot_side(supervision::Part::RobotCamera, now);
    s.cursor.on_robot_side(supervision::Part::Arm, now);
    let id = s.executing();
    assert!(s.cue_texts().iter().any(|t| t == "robot camera lost") && s.cue_texts().iter().any(|t| t == "arm not responding"), "{:?}", s.cue_texts());
    assert_eq!(s.cancels(), 0, "the stop path is alive: the task is not stopped for it");
    let beats = s.heartbeats().len();
    for _ in 0..10 {
        s.step(None);
    }
    assert!(s.heartbeats().len() > beats);
    let now = s.now();
    s.cursor.on_robot_side(supervision::Part::RobotCamera, now);
    s.step(None);
    assert_eq!(s.cue_texts().iter().filter(|t| *t == "robot camera back").count(), 1);
    assert_eq!(s.cancels(), 0);
    // The arm is back: it may have restarted and forgotten the goal, which
    // would keep the cursor busy for good; the goal is cancelled instead.
    let now = s.now();
    s.cursor.on_robot_side(supervision::Part::Arm, now);
    s.step(None);
    assert_eq!(s.cancel_ids(), [goal_id_for(id)]);
    assert_eq!(s.cursor.state_name(), "idle");
    assert!(s.cue_texts().iter().any(|t| t == "arm back"));
}

#[test]
fn an_arm_that_restarts_too_fast_to_fall_silent_and_forgets_the_goal_ends_the_task() {
    let mut s = Sim::new(1280, 720, vec![("drink", DRINK), ("stop", STOP)]);
    s.past_start_up();
    let id = s.executing();
    let arm = |goal: &str, now: f64| ArmState { frame_id: "base".into(), moving: !goal.is_empty(), goal_id: goal.into(), timestamp: now, ..Default::default() };
    // Running it, as it says every 50 ms: the task goes on.
    for _ in 0..40 {
        let now = s.now();
        s.out.extend(s.cursor.on_arm_state(&arm(&goal_id_for(id), now), now));
        s.step(None);
    }
    assert_eq!((s.cancels(), s.cursor.state_name()), (0, "busy"));
    // Restarted: never silent long enough to be missed, but it runs
    // nothing now. A moment of that is the final status still on its way;
    // past GAZE_ARM_LOST_GOAL_S the task is over and the user told.
    let since = s.now();
    while s.now() - since < 1.9 {
        let now = s.now();
        s.out.extend(s.cursor.on_arm_state(&arm("", now), now));
        s.step(None);
    }
    assert_eq!((s.cancels(), s.cursor.state_name()), (0, "busy"), "not before 2 s");
    while s.now() - since < 2.2 {
        let now = s.now();
        s.out.extend(s.cursor.on_arm_state(&arm("", now), now));
        s.step(None);
    }
    assert_eq!(s.cancel_ids(), [goal_id_for(id)]);
    assert_eq!(s.cursor.state_name(), "idle");
    assert_eq!(s.cue_texts().last().map(String::as_str), Some("the arm lost the task: look again"));
    assert!(!s.cue_texts().iter().any(|t| t == "arm not responding"), "it was never silent: {:?}", s.cue_texts());
}

#[test]
fn an_arm_running_another_goal_than_ours_has_lost_ours_and_naming_ours_again_resets_the_wait() {
    let mut s = Sim::new(1280, 720, vec![("drink", DRINK), ("stop", STOP)]);
    s.past_start_up();
    let id = s.executing();
    let arm = |goal: &str, now: f64| ArmState { frame_id: "base".into(), moving: true, goal_id: goal.into(), timestamp: now, ..Default::default() };
    let say = |s: &mut Sim, goal: &str, secs: f64| {
        let since = s.now();
        while s.now() - since < secs {
            let now = s.now();
            s.out.extend(s.cursor.on_arm_state(&arm(goal, now), now));
            s.step(None);
        }
    };
    say(&mut s, "selection-999", 1.5);
    say(&mut s, &goal_id_for(id), 0.1);
    say(&mut s, "selection-999", 1.5);
    assert_eq!((s.cancels(), s.cursor.state_name()), (0, "busy"), "1.5 s since ours was last named");
    say(&mut s, "selection-999", 0.6);
    assert_eq!(s.cancel_ids(), [goal_id_for(id)]);
    assert_eq!(s.cursor.state_name(), "idle");
}

fn look_again_sim(boxes: Vec<(&str, [f32; 4])>) -> Sim {
    let mut s = Sim::new(1280, 720, boxes);
    let cfg = CursorConfig { selection_rule: SelectionRule::LookAgain, ..CursorConfig::default() };
    s.cursor = GazeCursor::new(cfg, catalog()).unwrap();
    s
}

#[test]
fn under_look_again_a_dwell_names_the_task_and_only_the_look_back_selects() {
    let mut s = look_again_sim(vec![("drink", DRINK)]);
    let (x, y) = centre(1280, 720, DRINK);
    // Looking at the cup's card, however long, selects nothing.
    s.look(1, x, y, 2.5);
    assert!(s.selections().is_empty());
    assert_eq!(s.cues(), [CueKind::Confirm]);
    assert_eq!(s.cue_texts(), ["drink — look again to confirm"]);
    assert_eq!(s.cursor.state_name(), "awaiting-confirmation");
    // Away and back: the look back's short dwell selects, with the cutout
    // the first look took (and sent ahead: one cutout ahead in all).
    s.look(2, 0.1, 0.1, 0.3);
    s.look(3, x, y, 0.7);
    assert_eq!(s.selections().len(), 1);
    let sel = s.selections()[0].clone();
    assert_eq!((sel.task.as_str(), sel.fixation_id), ("drink", 3));
    assert!(sel.dwell_ms >= 500.0 && sel.dwell_ms < 650.0, "the look back's dwell: {}", sel.dwell_ms);
    assert_eq!(s.ahead().len(), 1);
    assert_eq!(s.ahead()[0].1, &sel.cutout);
    assert_eq!(s.cues(), [CueKind::Confirm, CueKind::Selected]);
    assert_eq!(s.cursor.state_name(), "pending");
}

#[test]
fn under_look_again_a_glance_away_too_short_for_a_fixation_counts_and_a_blink_does_not() {
    let (x, y) = centre(1280, 720, DRINK);
    // Eyes shut for 0.4 s on the card (no confident gaze), then the card
    // again: no look back.
    let mut s = look_again_sim(vec![("drink", DRINK)]);
    s.look(1, x, y, 1.5);
    s.gaze_at(0.4, x, y, 0.1);
    s.look(2, x, y, 0.8);
    assert!(s.selections().is_empty(), "a blink is no look away");
    // Confident gaze off the card for 0.4 s, no fixation there: the look back selects.
    let mut s = look_again_sim(vec![("drink", DRINK)]);
    s.look(1, x, y, 1.5);
    s.gaze_at(0.4, 0.1, 0.1, 0.95);
    s.look(2, x, y, 0.8);
    assert_eq!(s.selections().len(), 1);
    // Off the card for less than GAZE_CONFIRM_AWAY_S (a saccade's landing): no.
    let mut s = look_again_sim(vec![("drink", DRINK)]);
    s.look(1, x, y, 1.5);
    s.gaze_at(0.1, 0.1, 0.1, 0.95);
    s.look(2, x, y, 0.8);
    assert!(s.selections().is_empty());
}

#[test]
fn under_look_again_a_look_back_too_late_or_at_another_card_selects_nothing() {
    let pick = [300.0, 300.0, 60.0, 60.0];
    let mut s = look_again_sim(vec![("drink", DRINK), ("pick", pick), ("stop", STOP)]);
    let (x, y) = centre(1280, 720, DRINK);
    let (px, py) = centre(1280, 720, pick);
    // The window closes: "not confirmed", and the look back after it is
    // a first look again.
    s.look(1, x, y, 1.5);
    s.look(2, 0.1, 0.1, 3.0);
    assert_eq!(s.cue_texts(), ["drink — look again to confirm", "drink — not confirmed"]);
    assert_eq!(s.cursor.state_name(), "idle");
    s.look(3, x, y, 0.7);
    assert!(s.selections().is_empty(), "a short look after the window is no confirmation");
    // A fixation split on the card (a new id, the gaze never left) is no look back.
    s.look(4, 0.1, 0.1, 0.5);
    s.look(5, x, y, 1.2);
    s.look(6, x, y, 0.8);
    assert!(s.selections().is_empty());
    // Another card's dwell replaces the one awaiting; the look back at the
    // first card is then no confirmation of anything.
    s.look(7, px, py, 1.2);
    s.look(8, x, y, 0.7);
    assert!(s.selections().is_empty());
    assert_eq!(s.cues().iter().filter(|k| **k == CueKind::Confirm).count(), 3, "{:?}", s.cue_texts());
    // The stop card while one awaits: cancelled, and anything running stopped.
    let (sx, sy) = centre(1280, 720, STOP);
    s.look(9, sx, sy, 1.2);
    assert_eq!(s.cursor.state_name(), "idle");
    assert_eq!(s.cancel_ids(), [CANCEL_ALL.to_string()]);
    assert!(s.selections().is_empty());
}

#[test]
fn the_selection_rule_is_a_setting_named_by_its_name() {
    let get = |v: &'static str| move |k: &str| (k == "GAZE_SELECTION_RULE").then(|| v.to_string());
    assert_eq!(CursorConfig::from_settings(get("look-again")).unwrap().selection_rule, SelectionRule::LookAgain);
    assert_eq!(CursorConfig::from_settings(get("dwell")).unwrap().selection_rule, SelectionRule::Dwell);
    assert_eq!(CursorConfig::from_settings(|_| None).unwrap().selection_rule, SelectionRule::Dwell);
    let e = CursorConfig::from_settings(get("blink")).unwrap_err();
    assert!(e.key == "GAZE_SELECTION_RULE" && e.expected.contains("look-again"), "{e}");
    let bad = CursorConfig { selection_rule: SelectionRule::LookAgain, confirm_window_s: 0.4, ..CursorConfig::default() };
    assert_eq!(GazeCursor::new(bad, catalog()).err().map(|e| e.key), Some("GAZE_CONFIRM_WINDOW_S".into()), "a window shorter than its dwell cannot be met");
}

#[test]
fn under_look_again_a_long_look_elsewhere_or_a_glance_at_another_card_is_no_look_back() {
    let pick = [300.0, 300.0, 60.0, 60.0];
    let (x, y) = centre(1280, 720, DRINK);
    let (px, py) = centre(1280, 720, pick);
    // Away for longer than GAZE_CONFIRM_MAX_AWAY_S, back within the window:
    // what just looking does (look elsewhere, come back later).
    let mut s = look_again_sim(vec![("drink", DRINK), ("pick", pick)]);
    s.look(1, x, y, 1.5);
    s.look(2, 0.1, 0.1, 1.5);
    s.look(3, x, y, 0.8);
    assert!(s.selections().is_empty());
    assert_eq!(s.cue_texts(), ["drink — look again to confirm", "drink — not confirmed"]);
    // A glance at another card, then back: scanning the cards, not confirming.
    let mut s = look_again_sim(vec![("drink", DRINK), ("pick", pick)]);
    s.look(1, x, y, 1.5);
    s.look(2, px, py, 0.5);
    s.look(3, x, y, 0.8);
    assert!(s.selections().is_empty());
    assert_eq!(s.cue_texts(), ["drink — look again to confirm", "drink — not confirmed"]);
    // The same with a brief look at a bare point: confirmed.
    let mut s = look_again_sim(vec![("drink", DRINK), ("pick", pick)]);
    s.look(1, x, y, 1.5);
    s.look(2, 0.1, 0.1, 0.5);
    s.look(3, x, y, 0.8);
    assert_eq!(s.selections().len(), 1);
}
