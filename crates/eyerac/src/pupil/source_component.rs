//! The Pupil source as a dataflow component (`nodes/pupil-source`): its
//! settings, and each poll's events as messages (`world_image`,
//! `fixation`, `gaze`), counted connections and outages (an outage logged
//! once, its retries quiet) and counted drops.

use std::time::Duration;

use super::frames::FrameFormat;
use super::source::{PupilSource, SourceConfig, SourceEvent};
use crate::component::{Dropped, Reaction, Source};
use crate::settings::{Declared, SettingError, Settings};

impl SourceConfig {
    /// From the `PUPIL_*` settings (nodes/pupil-source's README table);
    /// any missing one at its default.
    pub fn from_settings(get: impl Fn(&str) -> Option<String>) -> Result<Self, SettingError> {
        Self::read(&Settings::new(get))
    }

    /// The settings it reads.
    pub fn settings() -> Vec<Declared> {
        crate::settings::declared_by(Self::read)
    }

    fn read(s: &Settings) -> Result<Self, SettingError> {
        let d = SourceConfig::default();
        let formats = FrameFormat::ALL.map(FrameFormat::as_str);
        let format = s.choice("PUPIL_FRAME_FORMAT", d.format.as_str(), &formats, "the frames asked of Pupil Capture")?;
        let timeout_ms: u64 = s.integer("PUPIL_REQUEST_TIMEOUT_MS", d.request_timeout.as_millis() as u64, "Pupil Remote's request timeout")?;
        Ok(SourceConfig {
            host: s.text("PUPIL_HOST", &d.host, "Pupil Capture's host"),
            port: s.integer("PUPIL_PORT", d.port, "Pupil Remote's port (the embedded default's simulator: 50120)")?,
            format: FrameFormat::parse(format).expect("one of ALL"),
            gaze: s.flag("PUPIL_GAZE", d.gaze, "also subscribe to `gaze.` and send `gaze` (eyes shut stop the arm)")?,
            camera_id: s.text("PUPIL_CAMERA_ID", &d.camera_id, "`camera_id` written into every frame"),
            request_timeout: Duration::from_millis(timeout_ms),
            ..d
        })
    }
}

/// [`PupilSource`] with what its log says about the connection so far.
pub struct PupilSourceComponent {
    pub source: PupilSource,
    was_connected: bool,
    outage_logged: bool,
    batch: Vec<SourceEvent>,
}

impl PupilSourceComponent {
    pub fn new(source: PupilSource) -> Self {
        Self { source, was_connected: false, outage_logged: false, batch: Vec::new() }
    }
}

impl Source for PupilSourceComponent {
    fn name(&self) -> &'static str {
        "pupil-source"
    }

    fn poll(&mut self, wait: Duration) -> Reaction {
        let mut r = Reaction::default();
        self.source.poll(wait, &mut self.batch);
        for event in self.batch.drain(..) {
            match event {
                SourceEvent::World(img) => r.send("world_image", &img),
                SourceEvent::Fixation(f) => r.send("fixation", &f),
                SourceEvent::Gaze(g) => r.send("gaze", &g),
                SourceEvent::Connected { version, sub_port } => {
                    r.log.push(format!("connected to Pupil Capture {version} (bus port {sub_port})"));
                    r.event("connected");
                    (self.was_connected, self.outage_logged) = (true, false);
                }
                SourceEvent::Disconnected(why) => {
                    // Logged once per outage (also when Capture was never
                    // up); the retries while it stays down are quiet.
                    if !self.outage_logged {
                        let state = if self.was_connected { "disconnected" } else { "cannot reach Pupil Capture" };
                        r.log.push(format!("{state}: {why}; retrying with backoff"));
                        self.outage_logged = true;
                    }
                    r.event("disconnected");
                    self.was_connected = false;
                }
                SourceEvent::Dropped { kind, detail } => r.dropped.push(Dropped { kind, why: detail }),
            }
        }
        r
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_pupil_sources_settings_default_parse_and_name_the_bad_one() {
        let d = SourceConfig::from_settings(|_| None).unwrap();
        assert_eq!((d.host.as_str(), d.port, d.format, d.gaze, d.request_timeout), ("127.0.0.1", 50020, FrameFormat::Bgr, false, Duration::from_millis(500)));
        let set = |k: &str| match k {
            "PUPIL_HOST" => Some("10.0.0.2".to_string()),
            "PUPIL_PORT" => Some("50120".into()),
            "PUPIL_FRAME_FORMAT" => Some("jpeg".into()),
            "PUPIL_GAZE" => Some("yes".into()),
            "PUPIL_REQUEST_TIMEOUT_MS" => Some("250".into()),
            _ => None,
        };
        let c = SourceConfig::from_settings(set).unwrap();
        assert_eq!((c.host.as_str(), c.port, c.format, c.gaze, c.request_timeout), ("10.0.0.2", 50120, FrameFormat::Jpeg, true, Duration::from_millis(250)));
        for (key, value) in [("PUPIL_PORT", "70000"), ("PUPIL_FRAME_FORMAT", "png"), ("PUPIL_GAZE", "maybe"), ("PUPIL_REQUEST_TIMEOUT_MS", "-1")] {
            let e = SourceConfig::from_settings(|k: &str| (k == key).then(|| value.to_string())).unwrap_err();
            assert_eq!(e.key, key, "{e}");
        }
    }

    #[test]
    fn an_unreachable_capture_is_said_once_and_counted_at_every_retry() {
        // Nothing listens on this loopback port: every connection attempt fails.
        let cfg = SourceConfig { port: 9, request_timeout: Duration::from_millis(20), max_backoff: Duration::from_millis(20), ..SourceConfig::default() };
        let mut c = PupilSourceComponent::new(PupilSource::new(cfg));
        let mut lines = Vec::new();
        let mut outages = 0;
        let until = std::time::Instant::now() + Duration::from_millis(600);
        while std::time::Instant::now() < until {
            let r = c.poll(Duration::from_millis(20));
            assert!(r.sent.is_empty() && r.dropped.is_empty());
            lines.extend(r.log);
            outages += r.events.iter().filter(|(e, _)| e == "disconnected").count();
        }
        assert!(outages >= 2, "{outages} attempts");
        assert_eq!(lines.len(), 1, "{lines:?}");
        assert!(lines[0].starts_with("cannot reach Pupil Capture: "), "{lines:?}");
    }
}
