//! dora operator: the gaze cursor (`eyerac::gaze_cursor`) between the
//! Pupil source, the pictogram detector, the matcher and the robot.
//!
//! Inputs: `world_image` (Image), `pictograms` (Detections), `fixation`
//! (Fixation), `gaze` (Gaze, optional: its confidence drives the eyes-shut
//! stop), `robot_camera` (CameraInfo), `objects` (Detections), `arm_state`
//! (ArmState) — the last three optional; a silent one is cued to the
//! user, and an arm state naming no goal or another while a task runs ends
//! that task —, `match_result` (MatchResult),
//! `goal_status` (GoalStatus), `tick`
//! (a timer of 100 ms or faster: timeouts and the heartbeat). Outputs:
//! `selection` (Selection), `cue` (Cue), `cancel` (GoalCancel),
//! `heartbeat` (Heartbeat: wire it to the arm, which halts without it),
//! `cutout_ahead` (Image: the cutout a dwell still running will select,
//! for the matcher to describe early; a dataflow that does not wire it
//! loses only that head start).
//! Settings (`env:` of its runtime node): `EYERAC_CATALOG`
//! (config/tasks.yml) and the `GAZE_*` numbers of
//! `CursorConfig::from_settings`. A bad setting or catalog stops the
//! operator at its first event with the reason.

use std::collections::BTreeMap;

use arrow_array::Array;
use dora_operator_api::{DoraOperator, DoraOutputSender, DoraStatus, Event, register_operator};
use eyerac::catalog::Catalog;
use eyerac::gaze_cursor::supervision::Part;
use eyerac::gaze_cursor::{CursorConfig, GazeCursor, Output};
use eyerac::pupil::clock::host_now;
use eyerac::schema::{ArmState, CameraInfo, Detections, Fixation, Gaze, GoalStatus, Image, MatchResult, Message, Selection};
use eyerac::telemetry::Counters;

register_operator!(GazeCursorOperator);

pub struct GazeCursorOperator {
    cursor: Option<GazeCursor>,
    /// This instance's identity, in every selection it sends.
    producer: String,
    counters: Counters,
    seen_drops: BTreeMap<&'static str, u64>,
}

impl Default for GazeCursorOperator {
    fn default() -> Self {
        Self { cursor: None, producer: String::new(), counters: Counters::new("gaze-cursor"), seen_drops: BTreeMap::new() }
    }
}

fn start() -> eyre::Result<(GazeCursor, String)> {
    let (path, warning) = eyerac::catalog::path_from_settings(eyerac::settings::env);
    if let Some(w) = warning {
        eprintln!("gaze-cursor: {w}");
    }
    let catalog = Catalog::load(std::path::Path::new(&path))?;
    let mut cfg = CursorConfig::from_settings(eyerac::settings::env)?;
    // Unique across restarts and hot swaps: milliseconds since the epoch.
    cfg.first_selection_id = (host_now() * 1000.0) as u64;
    eprintln!("gaze-cursor: catalog {path} ({} tasks), {cfg:?}", catalog.tasks.len());
    // Which build answers from when: the load line and the messages' producer.
    let producer = eyerac::telemetry::announce_load("gaze-cursor", "eyerac_gaze_cursor", env!("CARGO_PKG_NAME"), env!("CARGO_PKG_VERSION"));
    Ok((GazeCursor::new(cfg, catalog)?, producer))
}

impl GazeCursorOperator {
    fn handle(&mut self, id: &str, a: &dyn Array, now: f64) -> Result<Vec<Output>, String> {
        let cursor = self.cursor.as_mut().expect("started");
        let parsed = match id {
            "world_image" => Image::from_arrow(a).map(|m| cursor.on_world_image(m, now)),
            "pictograms" => Detections::from_arrow(a).map(|m| cursor.on_detections(m, now)),
            "fixation" => Fixation::from_arrow(a).map(|m| cursor.on_fixation(m, now)),
            "gaze" => Gaze::from_arrow(a).map(|m| cursor.on_gaze(&m, now)),
            "robot_camera" => CameraInfo::from_arrow(a).map(|_| cursor.on_robot_side(Part::RobotCamera, now)),
            "objects" => Detections::from_arrow(a).map(|_| cursor.on_robot_side(Part::ObjectDetector, now)),
            "arm_state" => ArmState::from_arrow(a).map(|m| cursor.on_arm_state(&m, now)),
            "match_result" => MatchResult::from_arrow(a).map(|m| cursor.on_match_result(&m, now)),
            "goal_status" => GoalStatus::from_arrow(a).map(|m| cursor.on_goal_status(&m, now)),
            _ => Ok(cursor.tick(now)),
        };
        match parsed {
            Ok(out) => Ok(out),
            Err(e) => {
                self.counters.dropped("malformed-message", &format!("{id}: {e}"));
                Ok(Vec::new())
            }
        }
    }
}

impl DoraOperator for GazeCursorOperator {
    fn on_event(&mut self, event: &Event, sender: &mut DoraOutputSender) -> Result<DoraStatus, String> {
        if self.cursor.is_none() {
            let (cursor, producer) = start().map_err(|e| format!("gaze-cursor: {e}"))?;
            (self.cursor, self.producer) = (Some(cursor), producer);
        }
        let now = host_now();
        let out = match event {
            Event::Input { id, data, .. } => {
                self.counters.received(id);
                let mut out = self.handle(id, data.as_array().as_ref(), now)?;
                if *id != "tick" {
                    out.extend(self.cursor.as_mut().expect("started").tick(now));
                }
                out
            }
            Event::InputParseError { id, error } => {
                self.counters.dropped("unparsable-input", &format!("{id}: {error}"));
                Vec::new()
            }
            Event::Stop => {
                println!("{}", self.counters.summary_line());
                return Ok(DoraStatus::Stop);
            }
            _ => Vec::new(),
        };
        for o in out {
            let (name, array) = match o {
                Output::Selection(s) => ("selection", Selection { producer: self.producer.clone(), ..s }.to_arrow()),
                Output::CutoutAhead(c) => ("cutout_ahead", c.to_arrow()),
                Output::Cue(c) => {
                    eprintln!("gaze-cursor: cue {} ({}): {}", c.kind.as_str(), c.task, c.text);
                    ("cue", c.to_arrow())
                }
                Output::Cancel(c) => ("cancel", c.to_arrow()),
                Output::Heartbeat(h) => ("heartbeat", h.to_arrow()),
            };
            sender.send(name, array)?;
            self.counters.sent(name);
        }
        // New drops inside the cursor, logged and counted like any node's.
        let cursor = self.cursor.as_ref().expect("started");
        for (kind, n) in &cursor.drops {
            let seen = self.seen_drops.entry(kind).or_default();
            for _ in *seen..*n {
                self.counters.dropped(kind, &cursor.last_drop.as_deref().unwrap_or(""));
            }
            *seen = *n;
        }
        if let Some(line) = self.counters.progress() {
            eprintln!("{line}");
        }
        Ok(DoraStatus::Continue)
    }
}
