//! The gaze cursor as a dataflow component (`operators/gaze-cursor`):
//! each input handed to the cursor, its timeouts and heartbeat checked
//! after every input, its outputs sent with this instance's identity, and
//! the drops inside it counted as they happen.

use arrow_array::Array;

use super::supervision::Part;
use super::{CursorConfig, GazeCursor, Output};
use crate::catalog::Catalog;
use crate::component::{Component, Dropped, Reaction, StartError};
use crate::schema::{ArmState, CameraInfo, Detections, Fixation, Gaze, GoalStatus, Image, MatchResult, Message, Selection};
use crate::settings::{Declared, Settings};

pub struct CursorComponent {
    pub cursor: GazeCursor,
    /// The identity every selection carries (the operator's load line).
    pub producer: String,
}

impl CursorComponent {
    /// The cursor from its settings (`EYERAC_CATALOG`, `GAZE_*`), its
    /// selection ids starting at `now` in milliseconds since the epoch
    /// (unique across restarts and hot swaps), and the lines that say what
    /// it runs by. A bad setting or catalog: why.
    pub fn from_settings(get: impl Fn(&str) -> Option<String>, now: f64) -> Result<(Self, Vec<String>), StartError> {
        let s = Settings::new(get);
        let (path, warning) = crate::catalog::path_from(&s);
        let mut cfg = CursorConfig::read(&s)?;
        let catalog = Catalog::load(std::path::Path::new(&path))?;
        cfg.first_selection_id = (now * 1000.0) as u64;
        let mut lines: Vec<String> = warning.into_iter().collect();
        lines.push(format!("catalog {path} ({} tasks), {cfg:?}", catalog.tasks.len()));
        let cursor = GazeCursor::new(cfg, catalog)?;
        Ok((Self { cursor, producer: String::new() }, lines))
    }

    /// The settings it reads (operators/gaze-cursor's README table).
    pub fn settings() -> Vec<Declared> {
        crate::settings::declared_by(|s| (crate::catalog::path_from(s), CursorConfig::read(s)))
    }
}

/// Inputs `world_image`, `pictograms`, `fixation`, `gaze`, `robot_camera`,
/// `objects`, `arm_state`, `match_result`, `goal_status`, `tick`; outputs
/// `selection`, `cutout_ahead`, `cue` (logged), `cancel`, `heartbeat`.
impl Component for CursorComponent {
    fn name(&self) -> &'static str {
        "gaze-cursor"
    }

    fn on_input(&mut self, input: &str, data: &dyn Array, now: f64) -> Result<Reaction, Dropped> {
        let bad = |e: crate::schema::SchemaError| Dropped::bad_input(input, e);
        let c = &mut self.cursor;
        let mut out = match input {
            "world_image" => c.on_world_image(Image::from_arrow(data).map_err(bad)?, now),
            "pictograms" => c.on_detections(Detections::from_arrow(data).map_err(bad)?, now),
            "fixation" => c.on_fixation(Fixation::from_arrow(data).map_err(bad)?, now),
            "gaze" => c.on_gaze(&Gaze::from_arrow(data).map_err(bad)?, now),
            "robot_camera" => CameraInfo::from_arrow(data).map(|_| c.on_robot_side(Part::RobotCamera, now)).map_err(bad)?,
            "objects" => Detections::from_arrow(data).map(|_| c.on_robot_side(Part::ObjectDetector, now)).map_err(bad)?,
            "arm_state" => c.on_arm_state(&ArmState::from_arrow(data).map_err(bad)?, now),
            "match_result" => c.on_match_result(&MatchResult::from_arrow(data).map_err(bad)?, now),
            "goal_status" => c.on_goal_status(&GoalStatus::from_arrow(data).map_err(bad)?, now),
            "tick" => Vec::new(),
            other => return Err(Dropped::bad_input(other, "unexpected input")),
        };
        // Timeouts, supervision and the heartbeat run on every input, not
        // only on the timer: a stop look is never kept waiting for a tick.
        out.extend(c.tick(now));
        let mut r = Reaction::default();
        for o in out {
            match o {
                Output::Selection(s) => r.send("selection", &Selection { producer: self.producer.clone(), ..s }),
                Output::CutoutAhead(i) => r.send("cutout_ahead", &i),
                Output::Cue(cue) => {
                    r.log.push(format!("cue {} ({}): {}", cue.kind.as_str(), cue.task, cue.text));
                    r.send("cue", &cue);
                }
                Output::Cancel(x) => r.send("cancel", &x),
                Output::Heartbeat(h) => r.send("heartbeat", &h),
            }
        }
        // New drops inside the cursor, counted like any node's.
        self.cursor.drops.take_into(&mut r);
        Ok(r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn settings(key: &str) -> Option<String> {
        (key == "EYERAC_CATALOG").then(|| concat!(env!("CARGO_MANIFEST_DIR"), "/../../config/tasks.yml").to_string())
    }

    fn fixation(confidence: f64) -> Fixation {
        Fixation { id: 1, timestamp: 10.0, host_timestamp: 1010.0, norm_x: 0.5, norm_y: 0.5, duration_ms: 300.0, dispersion_deg: 0.5, confidence, method: "2d gaze".into() }
    }

    #[test]
    fn the_gaze_cursor_component_counts_each_drop_once_and_refuses_what_it_cannot_read() {
        let (mut c, lines) = CursorComponent::from_settings(settings, 1_800_000_000.5).unwrap();
        assert!(lines.iter().any(|l| l.starts_with("catalog ")), "{lines:?}");
        // Selection ids unique across restarts: they start at the start's instant.
        assert_eq!(c.cursor.config().first_selection_id, 1_800_000_000_500);
        // A fixation the cursor sets aside is counted by its kind, once.
        let r = c.on_input("fixation", fixation(0.1).to_arrow().as_ref(), 1010.5).unwrap();
        assert_eq!(r.dropped.iter().map(|d| d.kind).collect::<Vec<_>>(), ["low-confidence"]);
        assert!(r.dropped[0].why.contains("0.10"), "{:?}", r.dropped);
        let r = c.on_input("tick", fixation(0.9).to_arrow().as_ref(), 1010.6).unwrap();
        assert!(r.dropped.is_empty() && r.sent.iter().all(|(o, _)| *o != "selection"), "{:?}", r.dropped);
        // A message of another type, and an input it does not declare.
        let wrong = c.on_input("fixation", fixation(0.9).to_arrow().as_ref().slice(0, 0).as_ref(), 1010.7).unwrap_err();
        assert!(wrong.kind == "bad-input" && wrong.why.starts_with("fixation: "), "{wrong:?}");
        assert_eq!(c.on_input("gaze_point", fixation(0.9).to_arrow().as_ref(), 1010.8).unwrap_err().kind, "bad-input");
        // A bad setting names itself.
        let bad = CursorComponent::from_settings(|k: &str| if k == "GAZE_DWELL_S" { Some("long".into()) } else { settings(k) }, 0.0).err().unwrap();
        assert!(matches!(&bad, StartError::Setting(e) if e.key == "GAZE_DWELL_S"), "{bad}");
    }
}
