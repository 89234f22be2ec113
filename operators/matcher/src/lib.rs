//! dora operator: the matcher (`eyerac::matcher::service`, its `Component`). Inputs: `selection`
//! (Selection), `color` (Image, the robot's), `detections` (Detections of
//! the robot's image), `tick` (timer, for waits), and optionally
//! `cutout_ahead` (Image: the gaze cursor's cutout before its selection,
//! described at once so the selection finds its features ready). Output: `match_result`
//! (MatchResult: primary, and secondary where the task has one).
//! Settings (`env:`): `MATCH_RATIO` (0.75), `MATCH_MIN_MATCHES` (5),
//! `MATCH_MIN_INLIERS` (8), `MATCH_RANSAC_PX` (6), `MATCH_MASK_PICTOGRAM`
//! (false), `MATCH_SURROUND_MAX` (0.5; 0: off), `MATCH_SURROUND_MIN_INLIERS`
//! (6), `MATCH_ICON_MIN_CORRELATION` (0.3; 0: off), `MATCH_MIN_OBJECT_INLIERS`
//! (2), `MATCH_ROBOT_CARD_MARGIN` (-1: off; 0.15: matches on the
//! robot's cards do not count as the object's), `MATCH_CARD_MIN_FACE` (0.9; 0: cards found by their frame not used),
//! `MATCH_CARD_RIVAL_FACE` (0.6: a card from this face stops a decision as
//! a card alike), `MATCH_CARD_OTHER_FACE` (0.85: a card under this where
//! the matches place the cutout's shows another pictogram),
//! `MATCH_CARD_MAX_SURROUND` (0.4), `MATCH_CARD_MARGIN` (0.1),
//! `MATCH_CARD_MIN_MATCHES` (5), `MATCH_TWIN_MIN_UNLIKENESS` (0.65; 0: a
//! twin always refuses), `MATCH_TWIN_MIN_MARGIN` (0),
//! `MATCH_CARD_CONTEST_SHARE` (0.5: a card another box covers this much of
//! as its owner does is on neither; 0: off), `MATCH_CARD_ALIKE_SEEN_RATIO`
//! (0.8: two cards alike told apart by their objects' own features where
//! the one matched far worse is seen at least this large; 0: off),
//! `MATCH_CARD_TEXTURE_MIN` / `MATCH_CARD_TEXTURE_FINE_MIN` /
//! `MATCH_CARD_TEXTURE_MARGIN` (0.45 / 0.1 / 0.15: a card whose surround,
//! rectified by its frame, lines up with the cutout's decides; 0: off),
//! `MATCH_IN_THE_WILD` (true), `MATCH_MAX_FRAME_AGE_S` (1.0),
//! `MATCH_CONFIRM_K` / `MATCH_CONFIRM_N` / `MATCH_CONFIRM_IOU` (k-of-n
//! robot-frame confirmation; 1 / 1 / 0.5: off).

use dora_operator_api::{DoraOperator, DoraOutputSender, DoraStatus, Event, register_operator};
use eyerac::matcher::service::MatcherService;
use eyerac_operator::Operator;

register_operator!(MatcherOperator);

pub struct MatcherOperator(Operator<MatcherService>);

impl Default for MatcherOperator {
    fn default() -> Self {
        let service = MatcherService::from_settings(eyerac::settings::env).map(|mut s| {
            eprintln!("matcher: {:?}", s.cfg);
            // Which build answers from when: the load line and the results' producer.
            s.producer = eyerac::telemetry::announce_load("matcher", "eyerac_matcher", env!("CARGO_PKG_NAME"), env!("CARGO_PKG_VERSION"));
            s
        });
        Self(Operator::new("matcher", service))
    }
}

impl DoraOperator for MatcherOperator {
    fn on_event(&mut self, event: &Event, sender: &mut DoraOutputSender) -> Result<DoraStatus, String> {
        self.0.on_event(event, sender)
    }
}
