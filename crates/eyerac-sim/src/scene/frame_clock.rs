//! A simulated camera's frame schedule, one for both simulators (the Capture
//! simulator's world camera and the robot camera): frame `i` belongs to the
//! slot `[i / fps, (i + 1) / fps)` and is taken at an instant within it, the
//! instant it shows. A host that falls behind neither bursts the late
//! frames nor renumbers them: the frames whose slot passed are dropped, as a
//! camera at a fixed rate drops what its host does not take. So a frame's
//! index alone says, to within one period, when it was taken, which is what
//! the evaluation scores it by (`index / fps`). Numbering rendered frames
//! one after another instead let the index fall seconds behind the scene it
//! showed on a loaded host, and correct sends were scored false.
//! The frame shows the instant it is taken, not its slot's start: a
//! simulator's own rendering lag is not the pipeline's latency.

use crate::SimError;

/// One frame to capture now.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tick {
    pub index: u64,
    /// Seconds after the start that the frame is taken and shows; within
    /// its slot, `[index / fps, (index + 1) / fps)`.
    pub t: f64,
    /// Frames dropped just before this one (their time had passed).
    pub dropped: u64,
}

#[derive(Debug, Clone)]
pub struct FrameClock {
    fps: f64,
    next: u64,
}

impl FrameClock {
    pub fn new(fps: f64) -> Result<Self, SimError> {
        if !(fps.is_finite() && fps > 0.0) {
            return Err(SimError::invalid(format!("frame rate {fps}"), "not a positive number"));
        }
        Ok(Self { fps, next: 0 })
    }

    /// When the next frame is due, seconds after the start.
    pub fn next_due_s(&self) -> f64 {
        self.next as f64 / self.fps
    }

    /// The frame to take at `elapsed_s` after the start: None while the
    /// next one is not due yet; else the frame whose slot holds `elapsed_s`,
    /// those whose slot passed dropped.
    pub fn take(&mut self, elapsed_s: f64) -> Option<Tick> {
        if elapsed_s < self.next_due_s() {
            return None;
        }
        // `max`: rounding must never number a frame before the next one.
        let index = ((elapsed_s * self.fps).floor() as u64).max(self.next);
        let dropped = index - self.next;
        self.next = index + 1;
        Some(Tick { index, t: elapsed_s, dropped })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn on_time_frames_are_numbered_one_after_another() {
        let mut c = FrameClock::new(30.0).unwrap();
        assert_eq!(c.take(0.0), Some(Tick { index: 0, t: 0.0, dropped: 0 }));
        assert_eq!(c.take(0.01), None, "frame 1 is not due before 1/30 s");
        for i in 1..100u64 {
            // A little late each time, never a whole period.
            let at = i as f64 / 30.0 + 0.02;
            let tick = c.take(at).unwrap();
            assert_eq!((tick.index, tick.dropped), (i, 0));
            assert_eq!(tick.t, at);
            assert!(c.take(at).is_none());
        }
    }

    #[test]
    fn a_host_that_falls_behind_drops_frames_and_keeps_each_index_in_its_slot() {
        let mut c = FrameClock::new(10.0).unwrap();
        c.take(0.0).unwrap();
        // A 2.35 s stall: frames 1–22 were due meanwhile.
        let tick = c.take(2.35).unwrap();
        assert_eq!((tick.index, tick.dropped, tick.t), (23, 22, 2.35));
        // Then on time again, with no burst of late frames.
        assert!(c.take(2.36).is_none());
        assert_eq!(c.take(2.4).map(|t| (t.index, t.dropped)), Some((24, 0)));
        // Over a long run at a rate the host cannot render, the index never
        // falls behind the clock by a whole period.
        let mut c = FrameClock::new(30.0).unwrap();
        let mut at = 0.0;
        while at < 600.0 {
            if let Some(t) = c.take(at) {
                let slot = t.index as f64 / 30.0;
                assert!(slot <= at + 1e-9 && at < slot + 1.0 / 30.0 + 1e-9, "frame {} taken at {at} s", t.index);
            }
            at += 0.047; // a render that takes longer than a period
        }
    }

    #[test]
    fn a_rate_that_is_not_positive_is_refused() {
        for fps in [0.0, -5.0, f64::NAN, f64::INFINITY] {
            assert!(FrameClock::new(fps).is_err(), "{fps}");
        }
    }

    #[test]
    fn rounding_never_numbers_a_frame_twice() {
        let mut c = FrameClock::new(3.0).unwrap();
        let mut last = None;
        for i in 0..1000u64 {
            // Exactly at each due instant, as floating point gives it.
            if let Some(t) = c.take(i as f64 * (1.0 / 3.0)) {
                assert!(last.is_none_or(|l| t.index > l));
                last = Some(t.index);
            }
        }
        assert!(last.unwrap() >= 998);
    }
}
