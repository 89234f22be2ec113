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

/// A part of the stop path.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    EyeTracker,
    PictogramDetector,
}

impl Part {
    pub fn lost_text(self) -> &'static str {
        match self {
            Part::EyeTracker => "eye tracker lost",
            Part::PictogramDetector => "pictogram detector not answering",
        }
    }
    pub fn back_text(self) -> &'static str {
        match self {
            Part::EyeTracker => "eye tracker back",
            Part::PictogramDetector => "pictogram detector back",
        }
    }
}

#[derive(Debug, Clone, Default)]
pub struct Supervision {
    /// Arrival of the newest world frame, and of the first one after the
    /// last gap (the detector is judged from then on).
    world_at: Option<f64>,
    world_since: Option<f64>,
    pictograms_at: Option<f64>,
    /// The part told to the user as lost, if any.
    lost: Option<Part>,
    closed_since: Option<f64>,
    /// The stop for the current closure is done: the eyes must open first.
    closed_acted: bool,
}

impl Supervision {
    pub fn on_world_frame(&mut self, now: f64, timeout_s: f64) {
        if self.world_at.is_none_or(|t| now - t > timeout_s) {
            self.world_since = Some(now);
        }
        self.world_at = Some(now);
    }

    pub fn on_pictograms(&mut self, now: f64) {
        self.pictograms_at = Some(now);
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

    /// The lost part of the stop path, if one is (the eye tracker first:
    /// without frames the detector has nothing to answer). Nothing before
    /// the first world frame: a cursor that never saw the tracker has no
    /// goal of its own to guard, and says so once it has (see `changes`).
    pub fn fault(&self, now: f64, timeout_s: f64) -> Option<Part> {
        let world_at = self.world_at?;
        if now - world_at > timeout_s {
            return Some(Part::EyeTracker);
        }
        let since = self.pictograms_at.map_or(self.world_since.unwrap_or(world_at), |p| p.max(self.world_since.unwrap_or(p)));
        (now - since > timeout_s).then_some(Part::PictogramDetector)
    }

    /// Cues for what changed since the last call: a part lost, a part back.
    pub fn changes(&mut self, now: f64, timeout_s: f64) -> Vec<(CueKind, &'static str)> {
        let fault = self.fault(now, timeout_s);
        if fault == self.lost {
            return Vec::new();
        }
        let mut out = Vec::new();
        if let Some(p) = self.lost {
            // A detector with no frames to answer is not back.
            if !(p == Part::PictogramDetector && fault == Some(Part::EyeTracker)) {
                out.push((CueKind::Recovered, p.back_text()));
            }
        }
        if let Some(p) = fault {
            out.push((CueKind::Fault, p.lost_text()));
        }
        self.lost = fault;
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

    #[test]
    fn the_stop_path_is_alive_while_frames_and_detections_flow_and_lost_when_either_stops() {
        let mut s = Supervision::default();
        assert_eq!(s.fault(10.0, 1.0), None, "nothing seen yet: nothing to judge");
        for k in 0..20 {
            let t = k as f64 * 0.1;
            s.on_world_frame(t, 1.0);
            s.on_pictograms(t + 0.03);
            assert_eq!(s.fault(t + 0.05, 1.0), None);
        }
        // The detector stops answering; frames still come.
        for k in 20..40 {
            s.on_world_frame(k as f64 * 0.1, 1.0);
        }
        assert_eq!(s.fault(2.9, 1.0), None, "1.0 s since its last answer at 1.93 s is not yet lost");
        assert_eq!(s.fault(3.0, 1.0), Some(Part::PictogramDetector));
        // Then the frames stop too: the tracker is the fault.
        assert_eq!(s.fault(5.0, 1.0), Some(Part::EyeTracker));
    }

    #[test]
    fn a_detector_that_never_answers_is_lost_and_one_gets_time_after_the_frames_come_back() {
        let mut s = Supervision::default();
        for k in 0..15 {
            s.on_world_frame(k as f64 * 0.1, 1.0);
        }
        assert_eq!(s.fault(1.4, 1.0), Some(Part::PictogramDetector), "a model that failed to load");
        s.on_pictograms(1.45);
        // A tracker outage, then frames again: the detector is not blamed
        // for the time it had nothing to answer.
        for k in 50..62 {
            s.on_world_frame(k as f64 * 0.1, 1.0);
        }
        assert_eq!(s.fault(5.5, 1.0), None);
        assert_eq!(s.fault(6.1, 1.0), Some(Part::PictogramDetector));
    }

    #[test]
    fn a_lost_part_is_told_once_and_its_return_once() {
        let mut s = Supervision::default();
        s.on_world_frame(0.0, 1.0);
        s.on_pictograms(0.0);
        assert!(s.changes(0.5, 1.0).is_empty());
        assert_eq!(s.changes(1.5, 1.0), vec![(CueKind::Fault, "eye tracker lost")]);
        assert!(s.changes(2.0, 1.0).is_empty(), "told once");
        s.on_world_frame(2.5, 1.0);
        s.on_pictograms(2.5);
        assert_eq!(s.changes(2.6, 1.0), vec![(CueKind::Recovered, "eye tracker back")]);
        assert!(s.changes(2.7, 1.0).is_empty());
        // The detector goes quiet, then the tracker too: the detector is not "back".
        s.on_world_frame(3.5, 1.0);
        s.on_world_frame(4.0, 1.0);
        assert_eq!(s.changes(4.0, 1.0), vec![(CueKind::Fault, "pictogram detector not answering")]);
        assert_eq!(s.changes(5.5, 1.0), vec![(CueKind::Fault, "eye tracker lost")]);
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
