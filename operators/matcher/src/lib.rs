//! dora operator: the matcher (`eyerac::matcher`). Inputs: `selection`
//! (Selection), `color` (Image, the robot's), `detections` (Detections of
//! the robot's image), `tick` (timer, for waits), and optionally
//! `cutout_ahead` (Image: the gaze cursor's cutout before its selection,
//! described at once so the selection finds its features ready). Output: `match_result`
//! (MatchResult: primary, and secondary where the task has one).
//! Settings (`env:`): `MATCH_RATIO` (0.75), `MATCH_MIN_MATCHES` (5),
//! `MATCH_MIN_INLIERS` (8), `MATCH_RANSAC_PX` (6), `MATCH_MASK_PICTOGRAM`
//! (false), `MATCH_SURROUND_MAX` (0.5; 0: off), `MATCH_SURROUND_MIN_INLIERS`
//! (6), `MATCH_ICON_MIN_CORRELATION` (0.3; 0: off), `MATCH_MIN_OBJECT_INLIERS`
//! (2), `MATCH_CARD_MIN_FACE` (0.9; 0: cards found by their frame not used),
//! `MATCH_CARD_RIVAL_FACE` (0.6: a card from this face stops a decision as
//! a card alike), `MATCH_CARD_OTHER_FACE` (0.85: a card under this where
//! the matches place the cutout's shows another pictogram),
//! `MATCH_CARD_MAX_SURROUND` (0.4), `MATCH_CARD_MARGIN` (0.1),
//! `MATCH_CARD_MIN_MATCHES` (5), `MATCH_TWIN_MIN_UNLIKENESS` (0.65; 0: a
//! twin always refuses), `MATCH_TWIN_MIN_MARGIN` (0),
//! `MATCH_CARD_CONTEST_SHARE` (0.5: a card another box covers this much of
//! as its owner does is on neither; 0: off),
//! `MATCH_IN_THE_WILD` (true), `MATCH_MAX_FRAME_AGE_S` (1.0),
//! `MATCH_CONFIRM_K` / `MATCH_CONFIRM_N` / `MATCH_CONFIRM_IOU` (k-of-n
//! robot-frame confirmation; 1 / 1 / 0.5: off).

use arrow_array::Array;
use dora_operator_api::{DoraOperator, DoraOutputSender, DoraStatus, Event, register_operator};
use eyerac::matcher::service::MatcherService;
use eyerac::pupil::clock::host_now;
use eyerac::schema::{Detections, Image, Message, Selection};
use eyerac::settings::env;
use eyerac::telemetry::Counters;

register_operator!(MatcherOperator);

pub struct MatcherOperator {
    service: Result<MatcherService, String>,
    /// This instance's identity, in every result it sends.
    producer: String,
    counters: Counters,
}

fn start() -> eyre::Result<(MatcherService, String)> {
    let s = MatcherService::from_settings(env)?;
    eprintln!("matcher: {:?}", s.cfg);
    // Which build answers from when: the load line and the messages' producer.
    Ok((s, eyerac::telemetry::announce_load("matcher", "eyerac_matcher", env!("CARGO_PKG_NAME"), env!("CARGO_PKG_VERSION"))))
}

impl Default for MatcherOperator {
    fn default() -> Self {
        let started = start().map_err(|e| e.to_string());
        if let Err(e) = &started {
            eprintln!("matcher: cannot start: {e}");
        }
        let producer = started.as_ref().map(|s| s.1.clone()).unwrap_or_default();
        Self { service: started.map(|s| s.0), producer, counters: Counters::new("matcher") }
    }
}

impl DoraOperator for MatcherOperator {
    fn on_event(&mut self, event: &Event, sender: &mut DoraOutputSender) -> Result<DoraStatus, String> {
        let svc = self.service.as_mut().map_err(|e| format!("matcher: {e}"))?;
        let now = host_now();
        let results = match event {
            Event::Input { id, data, .. } => {
                self.counters.received(id);
                let a: &dyn Array = data.as_array().as_ref();
                let r = match *id {
                    "selection" => Selection::from_arrow(a).map(|s| svc.on_selection(s, now)),
                    "color" => Image::from_arrow(a).map(|i| svc.on_robot_image(i, now)),
                    "detections" => Detections::from_arrow(a).map(|d| svc.on_robot_detections(d, now)),
                    "cutout_ahead" => Image::from_arrow(a).map(|c| {
                        // Not described now: described when its selection comes.
                        if let Err(e) = svc.on_cutout_ahead(c) {
                            self.counters.dropped("cutout-not-described", &e);
                        }
                        Vec::new()
                    }),
                    _ => Ok(svc.tick(now)),
                };
                match r {
                    Ok(r) => r,
                    Err(e) => {
                        self.counters.dropped("malformed-message", &format!("{id}: {e}"));
                        Vec::new()
                    }
                }
            }
            Event::InputParseError { id, error } => {
                self.counters.dropped("unparsable-input", &format!("{id}: {error}"));
                Vec::new()
            }
            Event::Stop => {
                // How many decisions found their cutout described ahead.
                let (ahead, late) = svc.ahead.counts();
                self.counters.events.insert("cutout-described-ahead".into(), ahead);
                self.counters.events.insert("cutout-described-late".into(), late);
                println!("{}", self.counters.summary_line());
                return Ok(DoraStatus::Stop);
            }
            _ => Vec::new(),
        };
        // What deciding took, in this event (the frames' matching and verifying).
        let took_ms = (host_now() - now) * 1e3;
        for mut r in results {
            r.producer.clone_from(&self.producer);
            match &r.object {
                Ok((b, _)) => eprintln!("matcher: selection {} {} {}: {} box at ({:.0}, {:.0}), {} inliers ({took_ms:.0} ms)", r.selection_id, r.task, r.role.as_str(), b.label, b.x, b.y, r.inliers),
                Err(why) => eprintln!("matcher: selection {} {} {}: rejected ({took_ms:.0} ms): {why}", r.selection_id, r.task, r.role.as_str()),
            }
            sender.send("match_result", r.to_arrow())?;
            self.counters.sent("match_result");
        }
        Ok(DoraStatus::Continue)
    }
}
