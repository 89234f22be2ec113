//! A recorded robot camera played back as a dataflow source
//! (`nodes/realsense-source --replay`): each frame at its recorded time
//! (scaled by `speed`), as `color`, `depth` and `camera_info`; a damaged
//! frame is a counted drop, not the end of the replay.

use std::time::{Duration, Instant};

use crate::component::{Dropped, Reaction, Source};
use crate::schema::{CameraInfo, FrameRef};
use crate::session::RobotRecording;

pub struct RobotReplay {
    rec: RobotRecording,
    speed: f64,
    looped: bool,
    /// The recording's length, a frame period past its last frame.
    length_s: f64,
    /// When frame 0 went out: the clock starts with the first poll, not
    /// while the node is still joining its dataflow.
    start: Option<Instant>,
    index: u64,
}

/// A playback speed that is not a positive number.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("playback speed {0} must be positive")]
pub struct ReplaySpeedError(pub f64);

impl RobotReplay {
    /// `speed`: relative to the recording, positive; `looped`: start again
    /// at the end (device time and frame index keep increasing).
    pub fn new(rec: RobotRecording, speed: f64, looped: bool) -> Result<Self, ReplaySpeedError> {
        if !(speed > 0.0 && speed.is_finite()) {
            return Err(ReplaySpeedError(speed));
        }
        let n = rec.len();
        let period = if n > 1 { (rec.times[n - 1] - rec.times[0]) / (n - 1) as f64 } else { 0.1 };
        let length_s = rec.times[n - 1] - rec.times[0] + period;
        Ok(Self { rec, speed, looped, length_s, start: None, index: 0 })
    }

    pub fn recording(&self) -> &RobotRecording {
        &self.rec
    }

    pub fn length_s(&self) -> f64 {
        self.length_s
    }

    /// Frame `index`'s place in the recording and its recorded time, or None
    /// past the end of a replay that does not loop.
    fn due(&self) -> Option<(usize, f64)> {
        let n = self.rec.len();
        let (lap, i) = ((self.index as usize / n) as f64, self.index as usize % n);
        (lap == 0.0 || self.looped).then(|| (i, self.rec.times[i] - self.rec.times[0] + lap * self.length_s))
    }
}

impl Source for RobotReplay {
    fn name(&self) -> &'static str {
        "realsense-source"
    }

    fn poll(&mut self, wait: Duration) -> Reaction {
        let mut r = Reaction::default();
        let Some((i, t)) = self.due() else {
            std::thread::sleep(wait);
            return r;
        };
        let now = Instant::now();
        let due = *self.start.get_or_insert(now) + Duration::from_secs_f64(t / self.speed);
        if now < due {
            std::thread::sleep(wait.min(due - now));
            return r;
        }
        let frame = FrameRef { camera_id: self.rec.camera.camera_id.clone(), frame_index: self.index, timestamp: t, host_timestamp: crate::clock::host_now() };
        match self.rec.frame(i, frame) {
            Ok((color, depth)) => {
                r.send("color", &color);
                r.send("depth", &depth);
                r.send("camera_info", &CameraInfo { timestamp: t, ..self.rec.camera.clone() });
            }
            Err(e) => r.dropped.push(Dropped { kind: "bad-frame", why: e.to_string() }),
        }
        self.index += 1;
        r
    }

    fn is_done(&self) -> bool {
        self.due().is_none()
    }
}
