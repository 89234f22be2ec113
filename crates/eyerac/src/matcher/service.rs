//! The matcher between messages: pairs each selection with one robot frame
//! whose image and object detections belong together (same frame index),
//! and turns decisions into `MatchResult`s — primary, then secondary (never
//! the primary's box again). With k-of-n confirmation a selection is
//! decided on successive frames until `confirm::verdict` settles it.
//! Cutouts the gaze cursor sends ahead, while a dwell still runs, are
//! described then (`Ahead`), so a selection finds its cutout's features
//! ready: the same decision, sooner.

use std::cell::Cell;
use std::collections::VecDeque;

use super::confirm::{Confirmation, FrameVote, verdict};
use super::features::{Features, MatchError};
use super::{Decision, MatcherConfig, bgr, describe_cutout, find_object_in_image, gray};
use crate::schema::{BoundingBox, Detections, FrameRef, Image, MatchResult, ObjectRole, Selection};

pub struct MatcherService {
    pub cfg: MatcherConfig,
    /// Robot frames kept for pairing, at most (those past `max_frame_age_s`
    /// go first): at 30 fps the detections of a frame come several frames
    /// after its image, more on a loaded host.
    capacity: usize,
    /// A robot frame older than this (host clock) is not used.
    pub max_frame_age_s: f64,
    /// A selection waits this long for a usable robot frame.
    pub max_wait_s: f64,
    pub confirmation: Confirmation,
    frames: VecDeque<(FrameRef, Option<Image>, Option<Detections>)>,
    waiting: Vec<Pending>,
    pub ahead: Ahead,
    /// The identity every result carries (the operator's load line; empty
    /// where no operator loaded it).
    pub producer: String,
}

/// Cutouts described ahead of their selection: the newest few, each with
/// its features. A selection's cutout is looked up by its content, so a
/// cutout that differs in any pixel (or a gaze cursor that sends none) is
/// simply described when its selection comes.
#[derive(Default)]
pub struct Ahead {
    cutouts: VecDeque<(Image, Features)>,
    found: Cell<u64>,
    missed: Cell<u64>,
}

impl Ahead {
    /// Enough for a primary and a secondary look and one abandoned dwell.
    const KEPT: usize = 4;

    /// Describes `cutout` now and keeps it.
    pub fn describe(&mut self, cfg: &MatcherConfig, cutout: Image) -> Result<(), MatchError> {
        cutout.validate()?;
        if self.get(&cutout).is_some() {
            return Ok(());
        }
        let f = describe_cutout(cfg, &cutout)?;
        if self.cutouts.len() >= Self::KEPT {
            self.cutouts.pop_front();
        }
        self.cutouts.push_back((cutout, f));
        Ok(())
    }

    fn get(&self, cutout: &Image) -> Option<&Features> {
        self.cutouts.iter().find(|(c, _)| c == cutout).map(|(_, f)| f)
    }

    /// The features of a selection's cutout if it was described ahead,
    /// counted either way.
    pub fn features_of(&self, cutout: &Image) -> Option<&Features> {
        let f = self.get(cutout);
        let n = if f.is_some() { &self.found } else { &self.missed };
        n.set(n.get() + 1);
        f
    }

    /// Selection cutouts found described ahead, and not found.
    pub fn counts(&self) -> (u64, u64) {
        (self.found.get(), self.missed.get())
    }
}

/// A selection being decided: when it came, its frames' votes so far and
/// the last frame it was decided on.
struct Pending {
    selection: Selection,
    since: f64,
    votes: Vec<FrameVote>,
    last_frame: Option<u64>,
}

impl MatcherService {
    pub fn new(cfg: MatcherConfig) -> Self {
        Self {
            cfg,
            capacity: 64,
            max_frame_age_s: 1.0,
            max_wait_s: 1.0,
            confirmation: Confirmation::SINGLE,
            frames: VecDeque::new(),
            waiting: Vec::new(),
            ahead: Ahead::default(),
            producer: String::new(),
        }
    }

    /// The service from `MATCH_*` settings (a dataflow's `env:`;
    /// operators/matcher's README lists them), any missing one at its
    /// default; a malformed one is an error naming it.
    pub fn from_settings(get: impl Fn(&str) -> Option<String>) -> Result<Self, crate::settings::SettingError> {
        Self::read(&crate::settings::Settings::new(get))
    }

    /// The settings it reads (operators/matcher's README table).
    pub fn settings() -> Vec<crate::settings::Declared> {
        crate::settings::declared_by(Self::read)
    }

    fn read(s: &crate::settings::Settings) -> Result<Self, crate::settings::SettingError> {
        let d = MatcherConfig::default();
        let cfg = MatcherConfig {
            ratio: s.number("MATCH_RATIO", d.ratio, "Lowe's ratio test (the paper's 0.75)")?,
            min_matches: s.integer("MATCH_MIN_MATCHES", d.min_matches, "ratio-test matches a box needs (the paper's 5)")?,
            min_inliers: s.integer("MATCH_MIN_INLIERS", d.min_inliers, "homography inliers a verified match needs (without the surround check)")?,
            min_object_inliers: s.integer("MATCH_MIN_OBJECT_INLIERS", d.min_object_inliers, "verified matches that must lie off the card, on the object (0: no such rule)")?,
            robot_card_margin: s.number(
                "MATCH_ROBOT_CARD_MARGIN",
                d.robot_card_margin,
                "matches on a card the robot sees, its bounds grown by this share of its side, are not on the object (negative: off; 0.15 measured)",
            )?,
            ransac_px: s.number("MATCH_RANSAC_PX", d.ransac_px, "the homography's RANSAC reprojection threshold")?,
            mask_pictogram: s.flag("MATCH_MASK_PICTOGRAM", d.mask_pictogram, "leave the pictogram's own pixels out of the cutout's features")?,
            surround_max_distance: s.number("MATCH_SURROUND_MAX", d.surround_max_distance, "surround check (0: off): the colour distance allowed around the placed card")?,
            surround_min_inliers: s.integer("MATCH_SURROUND_MIN_INLIERS", d.surround_min_inliers, "homography inliers a box needs when its surround is checked")?,
            icon_min_correlation: s.number("MATCH_ICON_MIN_CORRELATION", d.icon_min_correlation, "the placed card's inside must correlate this with the robot's pixels (0: off)")?,
            card_min_face: s.number("MATCH_CARD_MIN_FACE", d.card_min_face, "a card found by its frame is the same pictogram at this correlation (0: cards not used)")?,
            card_rival_face: s.number("MATCH_CARD_RIVAL_FACE", d.card_rival_face, "a card correlating this may be the one looked at, seen worse: it stops a decision")?,
            card_other_face: s.number("MATCH_CARD_OTHER_FACE", d.card_other_face, "a card correlating under this shows another pictogram")?,
            card_max_surround: s.number("MATCH_CARD_MAX_SURROUND", d.card_max_surround, "the largest surround distance of the card chosen by its frame")?,
            card_margin: s.number("MATCH_CARD_MARGIN", d.card_margin, "the next card alike must be this much farther in surround distance")?,
            card_sure_surround: s.number(
                "MATCH_CARD_SURE_SURROUND",
                d.card_sure_surround,
                "a card chosen by its frame with a surround over this is sent only where the cutout's matches pass on its box",
            )?,
            card_min_matches: s.integer("MATCH_CARD_MIN_MATCHES", d.card_min_matches, "ratio-test matches the box of a card decided by its frame needs")?,
            twin_min_unlikeness: s.number("MATCH_TWIN_MIN_UNLIKENESS", d.twin_min_unlikeness, "a twin box is ruled out only looking at least this unlike the chosen (0: never)")?,
            twin_min_margin: s.number("MATCH_TWIN_MIN_MARGIN", d.twin_min_margin, "and the cutout's surround this much nearer the chosen box than the twin's")?,
            card_contest_share: s.number("MATCH_CARD_CONTEST_SHARE", d.card_contest_share, "another box covering this share of the card's owner's: no object chosen by it (0: off)")?,
            card_alike_seen_ratio: s.number(
                "MATCH_CARD_ALIKE_SEEN_RATIO",
                d.card_alike_seen_ratio,
                "two cards alike told apart by their objects' features where the other is seen this large (0: off)",
            )?,
            card_texture_min: s.number("MATCH_CARD_TEXTURE_MIN", d.card_texture_min, "a card whose surround, rectified by its frame, correlates this with the cutout's decides (0: off)")?,
            card_texture_fine_min: s.number("MATCH_CARD_TEXTURE_FINE_MIN", d.card_texture_fine_min, "and its fine texture (shading and outline taken out) this")?,
            card_texture_margin: s.number("MATCH_CARD_TEXTURE_MARGIN", d.card_texture_margin, "and every other card alike in view correlates this much less")?,
            in_the_wild: s.flag("MATCH_IN_THE_WILD", d.in_the_wild, "a match with no card in view (the robot sees the object, not its card)")?,
            cutout_short_px: s.number("MATCH_CUTOUT_SHORT_PX", d.cutout_short_px, "the cutout described at most this short side (0: as it comes)")?,
            ..d
        };
        let mut m = Self::new(cfg);
        m.max_frame_age_s = s.number("MATCH_MAX_FRAME_AGE_S", m.max_frame_age_s, "the robot frame matched against must be this fresh")?;
        let c = m.confirmation;
        m.confirmation = Confirmation {
            k: s.integer("MATCH_CONFIRM_K", c.k, "k-of-n confirmation: the same box in k of n robot frames (1: one frame decides)")?,
            n: s.integer("MATCH_CONFIRM_N", c.n, "k-of-n confirmation: of this many frames")?,
            min_iou: s.number("MATCH_CONFIRM_IOU", c.min_iou, "k-of-n confirmation: boxes this alike (IoU) are the same")?,
        }
        .validate()?;
        Ok(m)
    }

    fn slot(&mut self, f: &FrameRef) -> &mut (FrameRef, Option<Image>, Option<Detections>) {
        match self.frames.iter().position(|e| e.0.camera_id == f.camera_id && e.0.frame_index == f.frame_index) {
            Some(i) => &mut self.frames[i],
            None => {
                // A frame past the age limit is never used: it goes first.
                let (newest, max_age) = (f.host_timestamp, self.max_frame_age_s);
                self.frames.retain(|e| newest - e.0.host_timestamp <= max_age);
                if self.frames.len() >= self.capacity {
                    self.frames.pop_front();
                }
                self.frames.push_back((f.clone(), None, None));
                self.frames.back_mut().expect("pushed")
            }
        }
    }

    pub fn on_robot_image(&mut self, image: Image, now: f64) -> Vec<MatchResult> {
        let f = image.frame.clone();
        self.slot(&f).1 = Some(image);
        self.process(now)
    }

    pub fn on_robot_detections(&mut self, d: Detections, now: f64) -> Vec<MatchResult> {
        let f = d.frame.clone();
        self.slot(&f).2 = Some(d);
        self.process(now)
    }

    /// A cutout the gaze cursor sent ahead of its selection: described now.
    pub fn on_cutout_ahead(&mut self, cutout: Image) -> Result<(), MatchError> {
        self.ahead.describe(&self.cfg, cutout)
    }

    pub fn on_selection(&mut self, s: Selection, now: f64) -> Vec<MatchResult> {
        self.waiting.push(Pending { selection: s, since: now, votes: Vec::new(), last_frame: None });
        self.process(now)
    }

    pub fn tick(&mut self, now: f64) -> Vec<MatchResult> {
        self.process(now)
    }
}

/// Inputs `selection`, `color`, `detections`, `tick`, `cutout_ahead`;
/// output `match_result`, each logged with what deciding took in its input.
impl crate::component::Component for MatcherService {
    fn name(&self) -> &'static str {
        "matcher"
    }

    fn on_input(&mut self, input: &str, data: &dyn arrow_array::Array, now: f64) -> Result<crate::component::Reaction, crate::component::Dropped> {
        use crate::component::{Dropped, Reaction};
        use crate::schema::Message;
        let bad = |e: crate::schema::SchemaError| Dropped::bad_input(input, e);
        let started = std::time::Instant::now();
        let mut r = Reaction::default();
        let results = match input {
            "selection" => self.on_selection(Selection::from_arrow(data).map_err(bad)?, now),
            "color" => self.on_robot_image(Image::from_arrow(data).map_err(bad)?, now),
            "detections" => self.on_robot_detections(Detections::from_arrow(data).map_err(bad)?, now),
            "cutout_ahead" => {
                // Not described now: described when its selection comes.
                if let Err(e) = self.on_cutout_ahead(Image::from_arrow(data).map_err(bad)?) {
                    r.dropped.push(Dropped { kind: "cutout-not-described", why: e.to_string() });
                }
                Vec::new()
            }
            "tick" => self.tick(now),
            other => return Err(Dropped::bad_input(other, "unexpected input")),
        };
        // What deciding took, in this input (the frames' matching and verifying).
        let took_ms = started.elapsed().as_secs_f64() * 1e3;
        for mut m in results {
            m.producer.clone_from(&self.producer);
            r.log.push(match &m.object {
                Ok((b, _)) => format!("selection {} {} {}: {} box at ({:.0}, {:.0}), {} inliers ({took_ms:.0} ms)", m.selection_id, m.task, m.role.as_str(), b.label, b.x, b.y, m.inliers),
                Err(why) => format!("selection {} {} {}: rejected ({took_ms:.0} ms): {why}", m.selection_id, m.task, m.role.as_str()),
            });
            r.send("match_result", &m);
        }
        Ok(r)
    }

    /// How many decisions found their cutout described ahead.
    fn finish(&mut self) -> Result<crate::component::Reaction, crate::component::FinishError> {
        let (ahead, late) = self.ahead.counts();
        Ok(crate::component::Reaction { events: vec![("cutout-described-ahead".into(), ahead), ("cutout-described-late".into(), late)], ..Default::default() })
    }
}

impl MatcherService {
    /// The frame to decide on next: the newest complete, fresh frame at
    /// first, then the oldest complete one after the last frame used.
    fn next_frame(&self, after: Option<u64>, now: f64) -> Option<usize> {
        let usable = |i: &usize| {
            let (f, img, det) = &self.frames[*i];
            img.is_some() && det.is_some() && now - f.host_timestamp <= self.max_frame_age_s && after.is_none_or(|a| f.frame_index > a)
        };
        match after {
            None => (0..self.frames.len()).rev().find(usable),
            Some(_) => (0..self.frames.len()).find(usable),
        }
    }

    fn process(&mut self, now: f64) -> Vec<MatchResult> {
        let mut out = Vec::new();
        let mut i = 0;
        while i < self.waiting.len() {
            let mut settled = None;
            while settled.is_none() {
                let Some(f) = self.next_frame(self.waiting[i].last_frame, now) else { break };
                let (frame, img, det) = &self.frames[f];
                let p = &mut self.waiting[i];
                p.votes.push(match_selection(&self.cfg, &self.ahead, &p.selection, img.as_ref().expect("complete"), det.as_ref().expect("complete"), frame));
                p.last_frame = Some(frame.frame_index);
                settled = verdict(self.confirmation, &p.votes);
            }
            let p = &self.waiting[i];
            if settled.is_none() && now - p.since >= self.max_wait_s {
                // Out of time: decide on the frames there were.
                settled = Some(match p.votes.len() {
                    0 => rejections(&p.selection, &FrameRef::default(), "no fresh robot frame with detections"),
                    // With every frame in, a verdict always comes; the
                    // fallback only keeps a logic slip from sending.
                    n => verdict(Confirmation { n, ..self.confirmation }, &p.votes).unwrap_or_else(|| rejections(&p.selection, &FrameRef::default(), "confirmation undecided")),
                });
            }
            match settled {
                Some(r) => {
                    out.extend(r);
                    self.waiting.remove(i);
                }
                None => i += 1,
            }
        }
        out
    }
}

fn result(s: &Selection, role: ObjectRole, frame: &FrameRef, d: Decision, dets: &Detections) -> MatchResult {
    MatchResult {
        selection_id: s.selection_id,
        task: s.task.clone(),
        role,
        method: d.method,
        object: d.object.map(|i| (dets.boxes[i].clone(), dets.class_ids[i])),
        good_matches: d.good_matches,
        inliers: d.inliers,
        score: d.score,
        robot_frame: frame.clone(),
        deadline_host: s.deadline_host,
        card: d.card,
        producer: String::new(), // the operator names itself
    }
}

fn rejections(s: &Selection, frame: &FrameRef, why: &str) -> Vec<MatchResult> {
    let mut v = vec![MatchResult {
        selection_id: s.selection_id,
        task: s.task.clone(),
        role: ObjectRole::Primary,
        object: Err(why.into()),
        robot_frame: frame.clone(),
        deadline_host: s.deadline_host,
        ..MatchResult::default()
    }];
    if s.secondary_cutout.is_some() {
        v.push(MatchResult { role: ObjectRole::Secondary, ..v[0].clone() });
    }
    v
}

/// Decides one selection on one robot frame, with its cutouts' features
/// where they were described `ahead`.
pub fn match_selection(cfg: &MatcherConfig, ahead: &Ahead, s: &Selection, robot: &Image, dets: &Detections, frame: &FrameRef) -> Vec<MatchResult> {
    if (robot.width, robot.height) != (dets.image_width, dets.image_height) {
        return rejections(s, frame, "robot detections are for another image size");
    }
    // Colour where there is colour (the surround check needs it); once for
    // both objects.
    let robot = match bgr(robot).and_then(|c| c.map_or_else(|| gray(robot), Ok)) {
        Ok(m) => m,
        Err(e) => return rejections(s, frame, &format!("matcher error: {e}")),
    };
    let decide = |cutout: &Image, card: Option<&BoundingBox>, allowed: &[String], exclude: Option<usize>| -> Result<Decision, MatchError> {
        find_object_in_image(cfg, cutout, ahead.features_of(cutout), card, allowed, &robot, dets, exclude)
    };
    // The card in cutout pixels, for masking.
    let card = BoundingBox { x: s.pictogram.x - s.cutout_x as f32, y: s.pictogram.y - s.cutout_y as f32, ..s.pictogram.clone() };
    let primary = match decide(&s.cutout, Some(&card), &s.allowed_classes, None) {
        Ok(d) => d,
        Err(e) => return rejections(s, frame, &format!("matcher error: {e}")),
    };
    let taken = primary.object.clone().ok();
    let mut out = vec![result(s, ObjectRole::Primary, frame, primary, dets)];
    if let Some(sec) = &s.secondary_cutout {
        let r = match taken {
            None => MatchResult { role: ObjectRole::Secondary, object: Err("primary object not found".into()), method: None, good_matches: 0, inliers: 0, score: 0.0, card: None, ..out[0].clone() },
            Some(p) => match decide(sec, None, &s.secondary_classes, Some(p)) {
                Ok(d) => result(s, ObjectRole::Secondary, frame, d, dets),
                Err(e) => MatchResult { role: ObjectRole::Secondary, object: Err(format!("matcher error: {e}")), card: None, ..out[0].clone() },
            },
        };
        out.push(r);
    }
    out
}
