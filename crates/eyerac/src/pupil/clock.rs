//! Pupil-clock ↔ host-clock offset from Pupil Remote's `t` replies.
//!
//! Each sample brackets a Pupil timestamp between the host times the request
//! left and the reply came back; the sample with the shortest round trip gives
//! the tightest offset (Cristian's algorithm over a sliding window).

use std::collections::VecDeque;

pub use crate::clock::host_now;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClockSample {
    pub host_send: f64,
    pub pupil: f64,
    pub host_recv: f64,
}

impl ClockSample {
    pub fn rtt(&self) -> f64 {
        self.host_recv - self.host_send
    }
    /// Pupil time minus host time at the round trip's midpoint.
    pub fn offset(&self) -> f64 {
        self.pupil - (self.host_send + self.host_recv) / 2.0
    }
}

#[derive(Debug, Clone)]
pub struct ClockOffset {
    window: VecDeque<ClockSample>,
    capacity: usize,
}

impl Default for ClockOffset {
    fn default() -> Self {
        Self::new(16)
    }
}

impl ClockOffset {
    pub fn new(capacity: usize) -> Self {
        Self { window: VecDeque::new(), capacity: capacity.max(1) }
    }

    /// Adds a sample; returns false (and ignores it) when it is not usable.
    /// A sample that contradicts the window by far more than both round trips
    /// means the Pupil clock was re-based (`T`, restart): the window restarts.
    pub fn add(&mut self, s: ClockSample) -> bool {
        if ![s.host_send, s.pupil, s.host_recv].iter().all(|v| v.is_finite()) || s.rtt() < 0.0 {
            return false;
        }
        if let Some(best) = self.best()
            && (s.offset() - best.offset()).abs() > 10.0 * (s.rtt() + best.rtt()) + 0.010
        {
            self.window.clear();
        }
        if self.window.len() == self.capacity {
            self.window.pop_front();
        }
        self.window.push_back(s);
        true
    }

    pub fn reset(&mut self) {
        self.window.clear();
    }

    fn best(&self) -> Option<&ClockSample> {
        self.window.iter().min_by(|a, b| a.rtt().total_cmp(&b.rtt()))
    }

    /// Pupil time − host time, seconds.
    pub fn offset(&self) -> Option<f64> {
        self.best().map(ClockSample::offset)
    }

    /// Half the best round trip: the bound on the offset's error.
    pub fn uncertainty(&self) -> Option<f64> {
        self.best().map(|s| s.rtt() / 2.0)
    }

    pub fn to_host(&self, pupil_time: f64) -> Option<f64> {
        self.offset().map(|o| pupil_time - o)
    }

    pub fn to_pupil(&self, host_time: f64) -> Option<f64> {
        self.offset().map(|o| host_time + o)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn s(send: f64, pupil: f64, recv: f64) -> ClockSample {
        ClockSample { host_send: send, pupil, host_recv: recv }
    }

    #[test]
    fn shortest_round_trip_wins() {
        let mut c = ClockOffset::default();
        assert_eq!(c.offset(), None);
        assert!(c.add(s(1000.0, 10.020, 1000.030)));
        assert!(c.add(s(1001.0, 11.001, 1001.002)));
        assert!((c.offset().unwrap() - (11.001 - 1001.001)).abs() < 1e-9);
        assert!((c.uncertainty().unwrap() - 0.001).abs() < 1e-9);
        assert!((c.to_host(12.0).unwrap() - 1002.0).abs() < 1e-6);
        assert!((c.to_pupil(1002.0).unwrap() - 12.0).abs() < 1e-6);
    }

    #[test]
    fn rebased_clock_restarts_the_window() {
        let mut c = ClockOffset::default();
        c.add(s(1000.0, 10.0, 1000.001));
        c.add(s(1001.0, 500.0, 1001.004));
        assert!((c.offset().unwrap() - (500.0 - 1001.002)).abs() < 1e-9);
    }

    #[test]
    fn unusable_samples_are_ignored() {
        let mut c = ClockOffset::default();
        assert!(!c.add(s(1.0, f64::NAN, 1.1)));
        assert!(!c.add(s(2.0, 1.0, 1.9)));
        assert_eq!(c.offset(), None);
    }

    #[test]
    fn window_is_bounded() {
        let mut c = ClockOffset::new(3);
        for i in 0..10 {
            c.add(s(i as f64, i as f64 + 5.0, i as f64 + 0.001 * (10 - i) as f64));
        }
        assert_eq!(c.window.len(), 3);
    }
}
