//! The Pupil Capture simulator's node (`nodes/pupil-capture-sim`): its
//! settings, the world it serves (a scenario's user view, image frames or
//! a test pattern, with a gaze script) and, under dora, the one dora output
//! it has — `pictograms`, the simulated pictogram detector's boxes of each
//! world frame from the scene's truth — as a [`Source`]. Pupil Remote,
//! frames and fixations go over ZMQ, as the real Capture's do
//! ([`crate::capture`]).

use crate::SimError;
use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, sync_channel};
use std::time::Duration;

use eyerac::clock::host_now;
use eyerac::component::{Reaction, Source};
use eyerac::schema::FrameRef;
use eyerac::settings::{Declared, SettingError, Settings};

use crate::capture::{FixationParams, GazeScript, ScriptedWorld, SimConfig, WorldCamera, WorldFeed, WorldFrames, WorldTruth};
use crate::scene::detector::SimulatedDetector;
use crate::scene::export::DatasetKind;
use crate::scene::scenario::{Prerendered, Scenario, UserView, repo_root_of};
use crate::scene::truth::FrameTruth;

/// What its settings ask for, before anything is loaded or bound.
#[derive(Debug, Clone, PartialEq)]
pub struct CaptureSettings {
    pub host: String,
    pub port: u16,
    pub world: Option<PathBuf>,
    pub pattern: (u32, u32),
    pub gaze: Option<PathBuf>,
    pub scenario: Option<PathBuf>,
    pub render_scale: f64,
    pub prerender_passes: u32,
    pub fps: f64,
    pub seed: u64,
    pub publish_gaze: bool,
    pub fixation: FixationParams,
    pub max_frames: Option<u64>,
    pub detector: Option<SimulatedDetector>,
    pub camera_id: String,
}

impl CaptureSettings {
    pub fn from_settings(get: impl Fn(&str) -> Option<String>) -> Result<Self, SettingError> {
        Self::read(&Settings::new(get))
    }

    /// The settings it reads (nodes/pupil-capture-sim's README table).
    pub fn settings() -> Vec<Declared> {
        eyerac::settings::declared_by(Self::read)
    }

    fn read(s: &Settings) -> Result<Self, SettingError> {
        let d = FixationParams::default();
        let path = |v: Option<String>| v.map(PathBuf::from);
        let c = Self {
            host: s.text("SIM_HOST", "127.0.0.1", "the address to bind (keep it on loopback unless you mean otherwise)"),
            port: s.integer("SIM_PORT", 50020u16, "Pupil Remote's port (0: any free port, printed at start)")?,
            world: path(s.optional("SIM_WORLD", "world frames: an image file or a folder of png/jpg frames (unset: a test pattern)")),
            pattern: (s.integer("SIM_WIDTH", 1280u32, "the test pattern's width (px)")?, s.integer("SIM_HEIGHT", 720u32, "the test pattern's height (px)")?),
            gaze: path(s.optional("SIM_GAZE", "a gaze script (YAML, scenarios/gaze/; unset: a steady look at the centre)")),
            scenario: path(s.optional("SIM_SCENARIO", "a scene-simulator scenario: frames ray-cast from the user's head, gaze from its looks (instead of SIM_WORLD and SIM_GAZE)")),
            render_scale: s.number("SIM_RENDER_SCALE", 0.5, "the share of the world camera's resolution a scenario is ray-cast at before scaling up")?,
            prerender_passes: s.integer("SIM_PRERENDER_PASSES", 0u32, "with a scenario: cast this many passes of its gaze script before serving, then serve them in a loop (0: cast live)")?,
            fps: s.number("SIM_FPS", 30.0, "world frames per second")?,
            seed: s.integer("SIM_SEED", 1u64, "the gaze noise's and the simulated detector's seed")?,
            publish_gaze: s.flag("SIM_PUBLISH_GAZE", false, "also publish gaze datums (`gaze.2d.01.`)")?,
            fixation: FixationParams {
                max_dispersion_deg: s.number("SIM_MAX_DISPERSION_DEG", d.max_dispersion_deg, "the fixation detector's maximum dispersion (Pupil's default)")?,
                min_duration_s: s.number("SIM_MIN_DURATION_MS", d.min_duration_s * 1000.0, "the fixation detector's minimum duration (Pupil's default)")? / 1000.0,
            },
            max_frames: s
                .custom("SIM_MAX_FRAMES", "integer", "none", "stop after this many world frames", |v| v.trim().parse().map_err(|_| SettingError::new("SIM_MAX_FRAMES", v, "a whole number")))?,
            detector: {
                let on = s.flag(
                    "SIM_PICTOGRAM_DETECTOR",
                    false,
                    "under dora, with a scenario: send `pictograms`, the simulated pictogram detector's boxes of every world frame (the scene's truth, in place of a trained model)",
                )?;
                let d = SimulatedDetector {
                    miss_rate: s.number("SIM_DETECTOR_MISS_RATE", 0.0, "the simulated detector's share of missed pictograms")?,
                    jitter_px: s.number("SIM_DETECTOR_JITTER_PX", 0.0, "the simulated detector's box-edge noise (σ)")?,
                    ..SimulatedDetector::new(DatasetKind::Pictograms)
                };
                on.then_some(d)
            },
            camera_id: s.text("SIM_CAMERA_ID", "world", "the camera id its frames get downstream (the Pupil source's PUPIL_CAMERA_ID)"),
        };
        if !(c.fps > 0.0 && c.fps <= 240.0) {
            return Err(SettingError::new("SIM_FPS", c.fps, "in (0, 240]"));
        }
        if !(c.render_scale > 0.0 && c.render_scale <= 1.0) {
            return Err(SettingError::new("SIM_RENDER_SCALE", c.render_scale, "in (0, 1]"));
        }
        if c.scenario.is_some() && (c.world.is_some() || c.gaze.is_some()) {
            return Err(SettingError::new("SIM_SCENARIO", "with SIM_WORLD or SIM_GAZE", "a scenario brings its own frames and gaze: choose one"));
        }
        if c.scenario.is_none() && (c.prerender_passes > 0 || c.detector.is_some()) {
            return Err(SettingError::new("SIM_PRERENDER_PASSES/SIM_PICTOGRAM_DETECTOR", "without SIM_SCENARIO", "need a scenario"));
        }
        Ok(Self {
            detector: c
                .detector
                .map(|d| SimulatedDetector { seed: c.seed, ..d })
                .map(|d| d.validate())
                .transpose()
                .map_err(|e| SettingError::new("SIM_DETECTOR_MISS_RATE/JITTER_PX", "", e.to_string()))?,
            ..c
        })
    }

    /// The simulator's configuration (its world loaded, cast ahead where
    /// asked) and, with the simulated detector, where each frame's truth
    /// arrives; with the lines that say what it serves.
    pub fn build(&self) -> Result<(SimConfig, Option<Receiver<WorldTruth>>, Vec<String>), SimError> {
        let mut lines = Vec::new();
        let world: Box<dyn WorldFeed> = match &self.scenario {
            Some(p) => {
                let mut s = Scenario::load(p, &repo_root_of(p))?;
                s.render_scale = self.render_scale;
                lines.push(format!("scenario {} ({})", s.spec.name, s.spec.description));
                if self.prerender_passes > 0 {
                    let started = std::time::Instant::now();
                    let p = Prerendered::new(s, self.prerender_passes, self.fps)?;
                    lines.push(format!("{} frames ({} passes of the gaze script) cast ahead in {:.1} s, served in a loop", p.len(), self.prerender_passes, started.elapsed().as_secs_f64()));
                    Box::new(p)
                } else {
                    Box::new(UserView(s))
                }
            }
            None => {
                let frames = match &self.world {
                    Some(p) => WorldFrames::from_path(p)?,
                    None => WorldFrames::Pattern { width: self.pattern.0, height: self.pattern.1 },
                };
                let gaze = match &self.gaze {
                    Some(p) => GazeScript::load(p)?,
                    None => GazeScript::centre(),
                };
                Box::new(ScriptedWorld::new(frames, gaze, WorldCamera::default(), self.seed))
            }
        };
        // A few frames of slack: the dora side converts and sends at once.
        let (truth_tx, truth_rx) = sync_channel(8);
        if let Some(d) = &self.detector {
            lines.push(format!("sending pictograms from {}", d.model_name()));
        }
        let has_truth = self.detector.is_some();
        let cfg = SimConfig {
            host: self.host.clone(),
            remote_port: self.port,
            fps: self.fps,
            world,
            fixation: self.fixation,
            publish_gaze: self.publish_gaze,
            max_frames: self.max_frames,
            truth: has_truth.then_some(truth_tx),
            ..SimConfig::default()
        };
        Ok((cfg, has_truth.then_some(truth_rx), lines))
    }
}

/// The simulator's dora side: each world frame's truth as the simulated
/// detector's `pictograms` (none without it); done when the simulator
/// stops.
pub struct PictogramTruth {
    pub truth: Option<(Receiver<WorldTruth>, SimulatedDetector)>,
    pub camera_id: String,
    pub stopped: Arc<AtomicBool>,
}

impl Source for PictogramTruth {
    fn name(&self) -> &'static str {
        "pupil-capture-sim"
    }

    fn poll(&mut self, wait: Duration) -> Reaction {
        let mut r = Reaction::default();
        let Some((truth, detector)) = &self.truth else {
            std::thread::sleep(wait);
            return r;
        };
        if let Ok(t) = truth.recv_timeout(wait) {
            for t in std::iter::once(t).chain(truth.try_iter()) {
                let frame = FrameRef { camera_id: self.camera_id.clone(), frame_index: t.index, timestamp: t.timestamp, host_timestamp: host_now() };
                r.send("pictograms", &detector.detect(&t.truth, frame));
            }
        }
        r
    }

    fn is_done(&self) -> bool {
        self.stopped.load(Ordering::Relaxed)
    }
}

// The scene's user view as the Capture simulator's world: here, above
// both, so that the scene never imports the simulator that serves it.
impl WorldFeed for UserView {
    fn frame(&mut self, index: u64, t: f64) -> Result<(u32, u32, Vec<u8>), SimError> {
        let bgr = self.0.render_user_pixels(index, t)?;
        Ok((self.0.head.width, self.0.head.height, bgr))
    }
    fn frame_with_truth(&mut self, index: u64, t: f64) -> Result<(u32, u32, Vec<u8>, Option<FrameTruth>), SimError> {
        let (bgr, truth) = self.0.render_user(index, t)?;
        Ok((self.0.head.width, self.0.head.height, bgr, Some(truth)))
    }
    fn gaze(&mut self, t: f64, sample: u64) -> Option<([f64; 2], f64)> {
        self.0.gaze(t, sample).map(|(p, c, _)| (p, c))
    }
    fn camera(&self) -> WorldCamera {
        WorldCamera::from_intrinsics(&self.0.head)
    }
}

impl WorldFeed for Prerendered {
    fn frame(&mut self, index: u64, _t: f64) -> Result<(u32, u32, Vec<u8>), SimError> {
        let bgr = self.scenario.full_resolution(std::borrow::Cow::Borrowed(&self.at(index).0))?;
        Ok((self.scenario.head.width, self.scenario.head.height, bgr))
    }
    fn frame_with_truth(&mut self, index: u64, t: f64) -> Result<(u32, u32, Vec<u8>, Option<FrameTruth>), SimError> {
        let (w, h, bgr) = self.frame(index, t)?;
        let truth = FrameTruth { frame_index: index, t, ..self.at(index).1.clone() };
        Ok((w, h, bgr, Some(truth)))
    }
    fn gaze(&mut self, t: f64, sample: u64) -> Option<([f64; 2], f64)> {
        self.scenario.gaze(t, sample).map(|(p, c, _)| (p, c))
    }
    fn camera(&self) -> WorldCamera {
        WorldCamera::from_intrinsics(&self.scenario.head)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_simulators_settings_name_what_does_not_go_together() {
        let from = |given: &'static [(&'static str, &'static str)]| CaptureSettings::from_settings(move |k| given.iter().find(|g| g.0 == k).map(|g| g.1.to_string()));
        let c = from(&[("SIM_SCENARIO", "scenarios/su1.yml"), ("SIM_PICTOGRAM_DETECTOR", "yes"), ("SIM_SEED", "7"), ("SIM_MAX_FRAMES", "40")]).unwrap();
        assert_eq!((c.port, c.fps, c.render_scale, c.max_frames), (50020, 30.0, 0.5, Some(40)));
        assert_eq!(c.detector.map(|d| d.seed), Some(7));
        assert_eq!(c.fixation, FixationParams::default());
        assert!(from(&[]).unwrap().detector.is_none());
        for (given, key) in [
            (&[("SIM_SCENARIO", "s.yml"), ("SIM_WORLD", "w.png")][..], "SIM_SCENARIO"),
            (&[("SIM_PICTOGRAM_DETECTOR", "1")][..], "SIM_PRERENDER_PASSES/SIM_PICTOGRAM_DETECTOR"),
            (&[("SIM_FPS", "0")][..], "SIM_FPS"),
            (&[("SIM_RENDER_SCALE", "2")][..], "SIM_RENDER_SCALE"),
            (&[("SIM_MAX_FRAMES", "-3")][..], "SIM_MAX_FRAMES"),
        ] {
            let given: Vec<(String, String)> = given.iter().map(|(k, v)| (k.to_string(), v.to_string())).collect();
            let e = CaptureSettings::from_settings(|k| given.iter().find(|g| g.0 == k).map(|g| g.1.clone())).unwrap_err();
            assert_eq!(e.key, key, "{given:?}");
        }
    }
}
