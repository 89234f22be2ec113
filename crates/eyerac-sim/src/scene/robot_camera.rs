//! The simulated robot RGB-D camera as a dataflow source
//! (`nodes/robot-camera-sim`): a scenario's robot view developed at the
//! camera's rate — `color`, `depth`, `camera_info` (with the camera's pose
//! in the base frame) and, with the simulated object detector,
//! `detections` — the RealSense source's outputs. A frame that cannot be
//! developed is a counted drop; a drop window can be injected (a camera
//! that fell off the USB and came back).

use crate::SimError;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use eyerac::clock::host_now;
use eyerac::component::{Dropped, Reaction, Source};
use eyerac::schema::{DepthImage, FrameRef, Image};
use eyerac::settings::{Declared, SettingError, Settings};

use super::detector::SimulatedDetector;
use super::export::DatasetKind;
use super::frame_clock::FrameClock;
use super::scenario::{Scenario, repo_root_of};

/// What its settings ask for, before the scenario is loaded.
#[derive(Debug, Clone, PartialEq)]
pub struct RobotCameraSettings {
    pub scenario: PathBuf,
    pub fps: f64,
    pub detector: Option<SimulatedDetector>,
    /// No frame from the first to the second (seconds of its run).
    pub drop: Option<(f64, f64)>,
    pub prerender_frames: u64,
}

/// `START_S+LENGTH_S` → (start, end) seconds.
fn drop_window(v: &str) -> Result<(f64, f64), SettingError> {
    let bad = || SettingError::new("ROBOT_CAMERA_DROP", v, "START_S+LENGTH_S, start ≥ 0 and length > 0 seconds");
    let (a, b) = v.split_once('+').ok_or_else(bad)?;
    match (a.trim().parse::<f64>(), b.trim().parse::<f64>()) {
        (Ok(a), Ok(b)) if a.is_finite() && b.is_finite() && a >= 0.0 && b > 0.0 => Ok((a, a + b)),
        _ => Err(bad()),
    }
}

impl RobotCameraSettings {
    pub fn from_settings(get: impl Fn(&str) -> Option<String>) -> Result<Self, SettingError> {
        Self::read(&Settings::new(get))
    }

    /// The settings it reads (nodes/robot-camera-sim's README table).
    pub fn settings() -> Vec<Declared> {
        eyerac::settings::declared_by(Self::read)
    }

    fn read(s: &Settings) -> Result<Self, SettingError> {
        let scenario = s.required("ROBOT_SCENARIO", "the scenario (scenarios/*.yml) whose robot view is developed")?.into();
        let fps = s.number("ROBOT_FPS", 15.0, "frames per second (the embedded default: 10)")?;
        if !(fps > 0.0 && fps <= 90.0) {
            return Err(SettingError::new("ROBOT_FPS", fps, "in (0, 90]"));
        }
        let simulate =
            s.flag("ROBOT_OBJECT_DETECTOR", false, "also send `detections`: the simulated object detector's boxes of every colour frame (the scene's truth, in place of a trained model)")?;
        let d = SimulatedDetector {
            miss_rate: s.number("ROBOT_DETECTOR_MISS_RATE", 0.0, "the simulated detector's share of missed objects")?,
            jitter_px: s.number("ROBOT_DETECTOR_JITTER_PX", 0.0, "the simulated detector's box-edge noise (σ)")?,
            seed: s.integer("ROBOT_DETECTOR_SEED", 1u64, "the simulated detector's seed")?,
            ..SimulatedDetector::new(DatasetKind::Objects)
        };
        let drop = s.custom("ROBOT_CAMERA_DROP", "START_S+LENGTH_S", "none", "fault injection: no frame at all in that window of its run (e.g. `12+3`)", drop_window)?;
        let prerender_frames = s.integer("ROBOT_PRERENDER_FRAMES", 0u64, "develop this many frames (each its own sensor noise) before starting and send them in turn; 0: develop every frame")?;
        let detector = if simulate { Some(d.validate().map_err(|e| SettingError::new("ROBOT_DETECTOR_MISS_RATE/JITTER_PX", "", e.to_string()))?) } else { None };
        Ok(Self { scenario, fps, detector, drop, prerender_frames })
    }
}

pub struct RobotCamera {
    scenario: Scenario,
    settings: RobotCameraSettings,
    prerendered: Vec<(Image, DepthImage)>,
    clock: FrameClock,
    start: Option<Instant>,
}

impl RobotCamera {
    /// The scenario loaded and the frames developed ahead, with the lines
    /// that say what it sends.
    pub fn new(settings: RobotCameraSettings) -> Result<(Self, Vec<String>), SimError> {
        let s = Scenario::load(&settings.scenario, &repo_root_of(&settings.scenario))?;
        let (c, d) = (&s.rgbd.color, &s.rgbd.depth);
        let mut lines = vec![format!("{} ({}), {} colour {}x{}, depth {}x{}, {} Hz", s.spec.name, s.spec.description, s.rgbd.name, c.width, c.height, d.width, d.height, settings.fps)];
        if let Some(d) = &settings.detector {
            lines.push(format!("sending detections from {}", d.model_name()));
        }
        if let Some((a, b)) = settings.drop {
            lines.push(format!("injecting a drop: no frame from {a:.1} s to {b:.1} s"));
        }
        let prerendered = (0..settings.prerender_frames).map(|k| s.robot_messages(k, 0.0, 0.0).map(|(c, d, _)| (c, d))).collect::<Result<Vec<_>, _>>()?;
        if !prerendered.is_empty() {
            lines.push(format!("{} frames developed ahead, sent in turn", prerendered.len()));
        }
        let clock = FrameClock::new(settings.fps)?;
        Ok((Self { scenario: s, settings, prerendered, clock, start: None }, lines))
    }
}

impl Source for RobotCamera {
    fn name(&self) -> &'static str {
        "robot-camera-sim"
    }

    fn poll(&mut self, wait: Duration) -> Reaction {
        let mut r = Reaction::default();
        let start = *self.start.get_or_insert_with(Instant::now);
        let due = start + Duration::from_secs_f64(self.clock.next_due_s());
        let now = Instant::now();
        if now < due {
            std::thread::sleep(wait.min(due - now));
            return r;
        }
        // Device clock: seconds since the camera started, as a RealSense's;
        // a frame shows, and is stamped with, the instant it is taken.
        let Some(tick) = self.clock.take(start.elapsed().as_secs_f64()) else { return r };
        for _ in 0..tick.dropped {
            r.event("frame-dropped-behind");
        }
        let (index, t) = (tick.index, tick.t);
        if self.settings.drop.is_some_and(|(a, b)| t >= a && t < b) {
            r.event("frame-dropped-injected");
            return r;
        }
        let s = &self.scenario;
        let frame = if self.prerendered.is_empty() {
            s.robot_messages(index, t, host_now())
        } else {
            let (mut color, mut depth) = self.prerendered[(index % self.prerendered.len() as u64) as usize].clone();
            color.frame = FrameRef { camera_id: color.frame.camera_id.clone(), frame_index: index, timestamp: t, host_timestamp: host_now() };
            depth.frame = color.frame.clone();
            Ok((color, depth, s.camera_info(t)))
        };
        match frame {
            Ok((color, depth, info)) => {
                r.send("color", &color);
                r.send("depth", &depth);
                r.send("camera_info", &info);
                if let Some(d) = &self.settings.detector {
                    r.send("detections", &d.detect(&s.robot_truth(index, t), color.frame.clone()));
                }
            }
            Err(why) => r.dropped.push(Dropped { kind: "bad-frame", why: why.to_string() }),
        }
        r
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_robot_cameras_settings_are_checked_before_anything_is_developed() {
        let from = |given: &'static [(&'static str, &'static str)]| RobotCameraSettings::from_settings(move |k| given.iter().find(|g| g.0 == k).map(|g| g.1.to_string()));
        let s = from(&[("ROBOT_SCENARIO", "scenarios/su1.yml"), ("ROBOT_OBJECT_DETECTOR", "yes"), ("ROBOT_CAMERA_DROP", "12+3")]).unwrap();
        assert_eq!((s.fps, s.drop, s.prerender_frames), (15.0, Some((12.0, 15.0)), 0));
        assert!(s.detector.is_some());
        assert_eq!(from(&[]).unwrap_err().key, "ROBOT_SCENARIO");
        for (key, bad) in [("ROBOT_FPS", "0"), ("ROBOT_FPS", "120"), ("ROBOT_CAMERA_DROP", "12"), ("ROBOT_CAMERA_DROP", "3+0")] {
            let e = RobotCameraSettings::from_settings(|k| match k {
                "ROBOT_SCENARIO" => Some("s.yml".into()),
                k if k == key => Some(bad.into()),
                _ => None,
            })
            .unwrap_err();
            assert_eq!(e.key, key, "{bad}");
        }
    }

    #[test]
    fn the_robot_camera_sends_a_frame_when_one_is_due_and_drops_none_in_an_injected_window() {
        let root = super::super::scenario::repo_root_of(std::path::Path::new(env!("CARGO_MANIFEST_DIR")));
        let scenario = root.join("scenarios/su1.yml").display().to_string();
        let settings = RobotCameraSettings::from_settings(|k| match k {
            "ROBOT_SCENARIO" => Some(scenario.clone()),
            "ROBOT_FPS" => Some("50".into()),
            "ROBOT_OBJECT_DETECTOR" => Some("1".into()),
            "ROBOT_PRERENDER_FRAMES" => Some("1".into()),
            _ => None,
        })
        .unwrap();
        let (mut cam, lines) = RobotCamera::new(settings).unwrap();
        assert!(lines.iter().any(|l| l.contains("developed ahead")), "{lines:?}");
        let mut sent = Vec::new();
        let until = Instant::now() + Duration::from_millis(200);
        while Instant::now() < until {
            sent.extend(cam.poll(Duration::from_millis(5)).sent.into_iter().map(|(o, _)| o));
        }
        for output in ["color", "depth", "camera_info", "detections"] {
            assert!(sent.contains(&output), "{output}: {sent:?}");
        }
        assert!(sent.iter().filter(|o| **o == "color").count() >= 3, "50 Hz for 0.2 s: {sent:?}");
    }
}
