//! Whether the user's stop path is alive, and whether their eyes are shut.
//!
//! The stop look needs three parts working: the eye tracker's world frames,
//! the pictogram detector's answers to them, and the gaze cursor itself.
//! While a goal of the cursor's may run it sends a heartbeat only when the
//! first two are alive (the third is shown by the heartbeat coming at all);
//! when one is lost for `stop_path_timeout_s` the cursor cancels the goal,
//! and the arm halts on the missing heartbeat whatever the cursor can
//! still do. A user who looks away or makes no fixation is not a fault:
//! only frames and detector answers count, not fixations.
//!
//! Eyes shut for `eyes_closed_stop_s` (gaze confidence below the cursor's
//! `min_confidence` all that time) is a second stop that needs no card.
//! Blinks last 0.1–0.4 s; the default 1.5 s is far from them.
//!
//! Host clock (`now` of arrival) throughout: what matters is how long the
//! cursor itself has heard nothing.

use crate::schema::CueKind;

/// Start-up: the parts come up one after another (the Pupil source
/// connects, a model loads) and their first gaps are no news to the user.
/// No fault is *told* in the first seconds after the cursor heard its
/// first message; what is still lost then is told then. The stop path's
/// own rule (cancel, no heartbeat) has no such grace.
pub const STARTUP_QUIET_S: f64 = 5.0;

/// A part the user depends on, watched by when its messages last came.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    /// The Pupil source's world frames.
    EyeTracker,
    /// Answers to those frames.
    PictogramDetector,
    /// The robot camera's frames (its camera info, sent with each).
    RobotCamera,
    /// Answers to those frames.
    ObjectDetector,
    /// The arm's state reports.
    Arm,
}

impl Part {
    const ALL: [Part; 5] = [Part::EyeTracker, Part::PictogramDetector, Part::RobotCamera, Part::ObjectDetector, Part::Arm];

    /// The part whose messages this one answers (a detector is not lost
    /// while its camera is: it has nothing to answer).
    fn answers(self) -> Option<Part> {
        match self {
            Part::PictogramDetector => Some(Part::EyeTracker),
            Part::ObjectDetector => Some(Part::RobotCamera),
            _ => None,
        }
    }

    /// Whether the stop look needs it.
    pub fn on_stop_path(self) -> bool {
        matches!(self, Part::EyeTracker | Part::PictogramDetector)
    }

    pub fn lost_text(self) -> &'static str {
        match self {
            Part::EyeTracker => "eye tracker lost",
            Part::PictogramDetector => "pictogram detector not answering",
            Part::RobotCamera => "robot camera lost",
            Part::ObjectDetector => "object detector not answering",
            Part::Arm => "arm not responding",
        }
    }
    /// What the user is told: its loss for a `fault` cue, else its return.
    pub fn cue_text(self, kind: CueKind) -> &'static str {
        if kind == CueKind::Fault { self.lost_text() } else { self.back_text() }
    }

    pub fn back_text(self) -> &'static str {
        match self {
            Part::EyeTracker => "eye tracker back",
            Part::PictogramDetector => "pictogram detector back",
            Part::RobotCamera => "robot camera back",
            Part::ObjectDetector => "object detector back",
            Part::Arm => "arm back",
        }
    }
}

/// When a part's messages came: the newest, and the first after the last
/// gap (a detector is judged from when its camera came back).
#[derive(Debug, Clone, Copy, Default)]
struct Watch {
    at: Option<f64>,
    since: Option<f64>,
    /// Told to the user as lost.
    told_lost: bool,
}

#[derive(Debug, Clone, Default)]
pub struct Supervision {
    watches: [Watch; 5],
    /// When the first message of any part came.
    first_heard: Option<f64>,
    closed_since: Option<f64>,
    /// The stop for the current closure is done: the eyes must open first.
    closed_acted: bool,
}

impl Supervision {
    fn watch(&self, p: Part) -> &Watch {
        &self.watches[p as usize]
    }

    /// A message of part `p` came.
    pub fn heard(&mut self, p: Part, now: f64, timeout_s: f64) {
        self.first_heard.get_or_insert(now);
        let w = &mut self.watches[p as usize];
        if w.at.is_none_or(|t| now - t > timeout_s) {
            w.since = Some(now);
        }
        w.at = Some(now);
    }

    /// One gaze datum's confidence (Pupil: near 0 with no pupil in view).
    pub fn on_gaze(&mut self, confidence: f64, min_confidence: f64, now: f64) {
        if confidence < min_confidence {
            self.closed_since.get_or_insert(now);
        } else {
            self.closed_since = None;
            self.closed_acted = false;
        }
    }

    /// Whether `p` is lost: silent for `timeout_s` since it was last heard
    /// — a detector since its camera's frames (re)started, even if it never
    /// answered (a model that did not load). A part never heard, or a
    /// detector whose camera is lost, is not (a dataflow without an arm
    /// state, say, is not told it lost one).
    pub fn is_lost(&self, p: Part, now: f64, timeout_s: f64) -> bool {
        match p.answers() {
            None => self.watch(p).at.is_some_and(|t| now - t > timeout_s),
            Some(source) => {
                let s = self.watch(source);
                let Some(source_at) = s.at else { return false };
                if now - source_at > timeout_s {
                    return false;
                }
                let from = s.since.unwrap_or(source_at);
                let last = self.watch(p).at.map_or(from, |a| a.max(from));
                now - last > timeout_s
            }
        }
    }

    /// The lost part of the stop path, if one is (the eye tracker first).
    pub fn stop_path_fault(&self, now: f64, timeout_s: f64) -> Option<Part> {
        Part::ALL.into_iter().filter(|p| p.on_stop_path()).find(|p| self.is_lost(*p, now, timeout_s))
    }

    /// Cues for what changed since the last call: a part lost, a part
    /// back; each once. A detector that goes quiet because its camera did
    /// is not said to be back. Every part is lost after `timeout_s` of
    /// silence but the object detector, after `object_detector_timeout_s`.
    pub fn changes(&mut self, now: f64, timeout_s: f64, object_detector_timeout_s: f64) -> Vec<(CueKind, Part)> {
        let mut out = Vec::new();
        if self.first_heard.is_none_or(|t| now - t < STARTUP_QUIET_S) {
            return out;
        }
        for p in Part::ALL {
            let timeout_s = if p == Part::ObjectDetector { object_detector_timeout_s } else { timeout_s };
            let lost = self.is_lost(p, now, timeout_s);
            let w = self.watches[p as usize];
            if lost && !w.told_lost {
                out.push((CueKind::Fault, p));
            } else if !lost && w.told_lost {
                let source_lost = p.answers().is_some_and(|s| self.is_lost(s, now, timeout_s));
                if source_lost {
                    continue; // still owed its "back" once it answers again
                }
                out.push((CueKind::Recovered, p));
            }
            self.watches[p as usize].told_lost = lost;
        }
        out
    }

    /// Whether the eyes have now been shut for `after_s` (once per closure;
    /// 0 turns the rule off).
    pub fn eyes_closed(&mut self, now: f64, after_s: f64) -> bool {
        if after_s <= 0.0 || self.closed_acted {
            return false;
        }
        let shut = self.closed_since.is_some_and(|t| now - t >= after_s);
        self.closed_acted = shut;
        shut
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn texts(changes: Vec<(CueKind, Part)>) -> Vec<(CueKind, &'static str)> {
        changes.into_iter().map(|(k, p)| (k, p.cue_text(k))).collect()
    }

    #[test]
    fn the_stop_path_is_alive_while_frames_and_detections_flow_and_lost_when_either_stops() {
        let mut s = Supervision::default();
        assert_eq!(s.stop_path_fault(10.0, 1.0), None, "nothing seen yet: nothing to judge");
        for k in 0..20 {
            let t = k as f64 * 0.1;
            s.heard(Part::EyeTracker, t, 1.0);
            s.heard(Part::PictogramDetector, t + 0.03, 1.0);
            assert_eq!(s.stop_path_fault(t + 0.05, 1.0), None);
        }
        // The detector stops answering; frames still come.
        for k in 20..40 {
            s.heard(Part::EyeTracker, k as f64 * 0.1, 1.0);
        }
        assert_eq!(s.stop_path_fault(2.9, 1.0), None, "1.0 s since its last answer at 1.93 s is not yet lost");
        assert_eq!(s.stop_path_fault(3.0, 1.0), Some(Part::PictogramDetector));
        // Then the frames stop too: the tracker is the fault.
        assert_eq!(s.stop_path_fault(5.0, 1.0), Some(Part::EyeTracker));
    }

    #[test]
    fn a_detector_that_never_answers_is_lost_and_one_gets_time_after_the_frames_come_back() {
        let mut s = Supervision::default();
        for k in 0..15 {
            s.heard(Part::EyeTracker, k as f64 * 0.1, 1.0);
        }
        assert_eq!(s.stop_path_fault(1.4, 1.0), Some(Part::PictogramDetector), "a model that failed to load");
        s.heard(Part::PictogramDetector, 1.45, 1.0);
        // A tracker outage, then frames again: the detector is not blamed
        // for the time it had nothing to answer.
        for k in 50..62 {
            s.heard(Part::EyeTracker, k as f64 * 0.1, 1.0);
        }
        assert_eq!(s.stop_path_fault(5.5, 1.0), None);
        assert_eq!(s.stop_path_fault(6.1, 1.0), Some(Part::PictogramDetector));
    }

    #[test]
    fn a_lost_part_is_told_once_and_its_return_once() {
        let mut s = Supervision { first_heard: Some(-10.0), ..Supervision::default() };
        s.heard(Part::EyeTracker, 0.0, 1.0);
        s.heard(Part::PictogramDetector, 0.0, 1.0);
        assert!(texts(s.changes(0.5, 1.0, 1.0)).is_empty());
        assert_eq!(texts(s.changes(1.5, 1.0, 1.0)), vec![(CueKind::Fault, "eye tracker lost")]);
        assert!(texts(s.changes(2.0, 1.0, 1.0)).is_empty(), "told once");
        s.heard(Part::EyeTracker, 2.5, 1.0);
        s.heard(Part::PictogramDetector, 2.5, 1.0);
        assert_eq!(texts(s.changes(2.6, 1.0, 1.0)), vec![(CueKind::Recovered, "eye tracker back")]);
        assert!(texts(s.changes(2.7, 1.0, 1.0)).is_empty());
        // The detector goes quiet, then the tracker too: the detector is not "back".
        s.heard(Part::EyeTracker, 3.5, 1.0);
        s.heard(Part::EyeTracker, 4.0, 1.0);
        assert_eq!(texts(s.changes(4.0, 1.0, 1.0)), vec![(CueKind::Fault, "pictogram detector not answering")]);
        assert_eq!(texts(s.changes(5.5, 1.0, 1.0)), vec![(CueKind::Fault, "eye tracker lost")]);
    }

    #[test]
    fn the_robot_side_parts_are_told_lost_and_back_without_touching_the_stop_path() {
        let mut s = Supervision { first_heard: Some(-10.0), ..Supervision::default() };
        let t = 1.0;
        for p in [Part::EyeTracker, Part::PictogramDetector] {
            for k in 0..=32 {
                s.heard(p, k as f64 * 0.1, t);
            }
        }
        s.heard(Part::RobotCamera, 0.0, t);
        s.heard(Part::ObjectDetector, 0.0, t);
        s.heard(Part::Arm, 0.0, t);
        assert!(texts(s.changes(0.5, t, t)).is_empty());
        // Camera and arm go silent; the stop path does not.
        let cues = texts(s.changes(1.5, t, t));
        assert_eq!(cues, vec![(CueKind::Fault, "robot camera lost"), (CueKind::Fault, "arm not responding")]);
        assert_eq!(s.stop_path_fault(1.5, t), None);
        // The camera comes back, its detector does not answer: lost, once.
        for k in 0..12 {
            s.heard(Part::RobotCamera, 2.0 + k as f64 * 0.1, t);
        }
        assert_eq!(texts(s.changes(2.5, t, t)), vec![(CueKind::Recovered, "robot camera back")]);
        assert_eq!(texts(s.changes(3.1, t, t)), vec![(CueKind::Fault, "object detector not answering")]);
        s.heard(Part::ObjectDetector, 3.15, t);
        s.heard(Part::Arm, 3.15, t);
        assert_eq!(texts(s.changes(3.2, t, t)), vec![(CueKind::Recovered, "object detector back"), (CueKind::Recovered, "arm back")]);
        // A dataflow that never sends arm states is never told it lost one.
        let mut no_arm = Supervision::default();
        no_arm.heard(Part::EyeTracker, 0.0, t);
        assert!(!no_arm.is_lost(Part::Arm, 100.0, t));
    }

    #[test]
    fn start_up_gaps_are_not_told_and_a_part_still_lost_after_them_is() {
        let mut s = Supervision::default();
        s.heard(Part::EyeTracker, 0.0, 1.0);
        // The detector's first answer comes 2 s after the first frame.
        for k in 0..40 {
            s.heard(Part::EyeTracker, k as f64 * 0.1, 1.0);
        }
        assert_eq!(s.stop_path_fault(1.5, 1.0), Some(Part::PictogramDetector), "the stop path's rule has no grace");
        assert!(texts(s.changes(1.5, 1.0, 1.0)).is_empty(), "not told during start-up");
        s.heard(Part::PictogramDetector, 2.0, 1.0);
        assert!(texts(s.changes(2.1, 1.0, 1.0)).is_empty());
        // The arm never came up: told once start-up is over — no, never
        // heard is never lost; the camera, heard once and gone, is.
        s.heard(Part::RobotCamera, 1.0, 1.0);
        for k in 20..60 {
            s.heard(Part::EyeTracker, k as f64 * 0.1, 1.0);
            s.heard(Part::PictogramDetector, k as f64 * 0.1, 1.0);
        }
        assert_eq!(texts(s.changes(5.5, 1.0, 1.0)), vec![(CueKind::Fault, "robot camera lost")]);
    }

    #[test]
    fn the_object_detector_is_told_lost_only_after_its_own_longer_silence() {
        // Everything answers every 0.1 s but the object detector, which
        // falls behind its camera for 1.5 s (on demand and niced, on a
        // loaded machine), then for 3.5 s.
        let t = 1.0;
        // What is told, at which tenth of a second.
        let told = |detector_t: f64| -> Vec<(i64, &'static str)> {
            let mut s = Supervision::default();
            let mut told = Vec::new();
            for k in 0..=150 {
                let now = k as f64 * 0.1;
                for p in [Part::EyeTracker, Part::PictogramDetector, Part::RobotCamera, Part::Arm] {
                    s.heard(p, now, t);
                }
                if !((6.0..7.5).contains(&now) || (9.0..12.5).contains(&now)) {
                    s.heard(Part::ObjectDetector, now, t);
                }
                told.extend(texts(s.changes(now, t, detector_t)).into_iter().map(|(_, text)| (k, text)));
            }
            told
        };
        // Silent from 9.0 (last heard 8.9): lost past 11.9, back at 12.5.
        assert_eq!(told(3.0), vec![(120, "object detector not answering"), (125, "object detector back")]);
        // The same gaps judged by the stop path's timeout: both told.
        assert_eq!(told(t).iter().filter(|(_, text)| *text == "object detector not answering").count(), 2);
    }

    #[test]
    fn eyes_shut_for_the_set_time_stop_once_per_closure_and_blinks_never() {
        let mut s = Supervision::default();
        // A blink: 0.3 s of low confidence.
        for k in 0..4 {
            s.on_gaze(0.05, 0.6, k as f64 * 0.1);
        }
        s.on_gaze(0.95, 0.6, 0.4);
        assert!(!s.eyes_closed(0.4, 1.5));
        // Shut from 1.0 s on.
        for k in 10..40 {
            let t = k as f64 * 0.1;
            s.on_gaze(0.02, 0.6, t);
            assert_eq!(s.eyes_closed(t, 1.5), (t - 2.5).abs() < 1e-9, "at {t}");
        }
        // Opened and shut again: a new stop.
        s.on_gaze(0.9, 0.6, 4.0);
        s.on_gaze(0.1, 0.6, 4.1);
        assert!(s.eyes_closed(5.6, 1.5));
        // Off.
        let mut off = Supervision::default();
        off.on_gaze(0.0, 0.6, 0.0);
        assert!(!off.eyes_closed(100.0, 0.0));
    }
}
