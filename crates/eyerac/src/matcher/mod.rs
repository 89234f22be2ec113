//! The matcher: finds, in the robot's view, the object the user selected,
//! from the cutout of the user's view (FLANN-AKAZE as in the paper), with
//! the paper's two modes and a geometric check the paper lacked:
//!
//! - **comparative**: the cutout against each robot box whose class the task
//!   allows; the best box wins if it has enough ratio-test matches;
//! - **in-the-wild** (no allowed box, or comparative rejects): the cutout
//!   against the whole robot image, seeded k-means (k = boxes + 1) on the
//!   matched keypoints, the largest cluster's box — gated, never ungated;
//! - **the card found by its frame** (`card`): where a robot box carries a
//!   card showing the cutout's pictogram, placed exactly by the card's own
//!   black frame, the card whose surround looks most like the cutout's
//!   decides (clearly ahead of any other card alike), its box still needing
//!   the paper's matches;
//! - **geometric verification** (where no such card is found): RANSAC
//!   homography inliers between cutout and robot keypoints as the decision
//!   score, so that a few chance matches between different scenes do not
//!   send a task (the paper's SU3), then the card's surround and face.
//!
//! The same card exists in many places (SU3.1), its object does not: no
//! decision rests on the card's pictogram alone.

pub mod card;
mod config;
pub mod confirm;
mod cutout;
pub mod features;
mod framed;
pub mod service;
mod surround;
mod texture;
mod verify;
mod view;
mod wild;
mod witness;

use opencv::core::Mat;

use crate::schema::{BoundingBox, Detections, Image, MatchMethod};
pub use features::MatchError;
use features::{Features, detect, ratio_matches};
pub use framed::cards_near_box;

pub use config::{MatcherConfig, Verification};
use cutout::*;
pub use cutout::{Cutout, bgr, card_in_cutout, cutout_features, cutout_of_image, describe_cutout, gray};
use framed::*;
use surround::*;
pub use surround::{icon_correlation, surround_distance, surround_ok};
pub use texture::{SurroundTexture, surround_texture};
use verify::*;
pub use verify::{fundamental_inliers, homography, homography_inliers};
use view::*;
pub use view::{RobotView, crop_features, frame_features};
use wild::*;
use witness::*;

/// The matcher's verdict on one object: a robot box index, or why not.
#[derive(Debug, Clone, PartialEq)]
pub struct Decision {
    pub object: Result<usize, String>,
    pub method: Option<MatchMethod>,
    pub good_matches: u32,
    pub inliers: u32,
    /// What decided: the pictogram's correlation where a card found by its
    /// frame decided; else inliers when verifying, else good matches.
    pub score: f64,
    /// The pictogram card in the robot image (TL, TR, BR, BL), where it was
    /// found by its frame or an accepted box's homography places it.
    pub card: Option<[[f32; 2]; 4]>,
    /// How well the surround's texture lined up, where it named the card.
    pub surround_texture: Option<f64>,
}

impl Decision {
    fn reject(reason: String, method: Option<MatchMethod>) -> Self {
        Self { object: Err(reason), method, good_matches: 0, inliers: 0, score: 0.0, card: None, surround_texture: None }
    }
}

/// Finds the selected object among the robot's detections. `robot`: the
/// robot image, 8-bit gray, or bgr8 (needed for the surround check).
/// `allowed`: class names the task accepts; `exclude`: a box already taken
/// (the primary object, when matching the secondary).
pub fn find_object(cfg: &MatcherConfig, cutout: &Cutout, allowed: &[String], robot: &Mat, dets: &Detections, exclude: Option<usize>) -> Result<Decision, MatchError> {
    decide(cfg, cutout, allowed, &RobotView::of(robot)?, dets, exclude)
}

/// `find_object` on the cutout as it comes in a selection (`pictogram` in
/// cutout pixels). Its features are `known` when they were described ahead
/// (`describe_cutout`, while the dwell ran); else they are detected here,
/// on a second thread (their AKAZE, ~12–20 ms on SU cutouts, is the largest
/// stage) while this one does the robot side that needs none — the framed
/// cards and the crop the card's box will be matched on. The same decision
/// either way.
pub fn find_object_in_image(
    cfg: &MatcherConfig,
    cutout: &Image,
    known: Option<&Features>,
    pictogram: Option<&BoundingBox>,
    allowed: &[String],
    robot: &Mat,
    dets: &Detections,
    exclude: Option<usize>,
) -> Result<Decision, MatchError> {
    let cut_gray = gray(cutout)?;
    let of_cutout = || {
        let c = Cutout::card_of(&cut_gray, pictogram)?;
        Ok::<_, MatchError>(match bgr(cutout)? {
            Some(colour) => c.with_colour(colour),
            None => c,
        })
    };
    if let Some(f) = known {
        let view = RobotView::of(robot)?;
        return decide(cfg, &of_cutout()?.with_features(cfg, f.try_clone()?)?, allowed, &view, dets, exclude);
    }
    std::thread::scope(|s| {
        let job = s.spawn(|| detect_cutout(cfg, &cut_gray));
        let ahead = (|| {
            let c = of_cutout()?;
            let view = RobotView::of(robot)?;
            card_side(cfg, &c, &view, dets, allowed, exclude)?;
            Ok::<_, MatchError>((c, view))
        })();
        let features = job.join().map_err(|_| MatchError::Panicked);
        let (c, view) = ahead?;
        decide(cfg, &c.with_features(cfg, features??)?, allowed, &view, dets, exclude)
    })
}

/// Boxes the task's classes allow, less the one taken.
fn candidates(dets: &Detections, allowed: &[String], exclude: Option<usize>) -> Vec<usize> {
    (0..dets.boxes.len()).filter(|&i| Some(i) != exclude && allowed.contains(&dets.boxes[i].label)).collect()
}

/// Every box but the one taken: in the wild any may carry the card.
fn all_boxes(dets: &Detections, exclude: Option<usize>) -> Vec<usize> {
    (0..dets.boxes.len()).filter(|&i| Some(i) != exclude).collect()
}

/// The part of `decide` that needs only the cutout's card, not its
/// features, run into `robot`'s caches: the card rule on the allowed boxes
/// (then, in the wild, on all) and the crops its box and every other box
/// are matched on.
fn card_side(cfg: &MatcherConfig, cutout: &Cutout, robot: &RobotView, dets: &Detections, allowed: &[String], exclude: Option<usize>) -> Result<(), MatchError> {
    let mut sets = vec![candidates(dets, allowed, exclude)];
    if cfg.in_the_wild {
        sets.push(all_boxes(dets, exclude));
    }
    for of in sets.iter().filter(|of| !of.is_empty()) {
        if let Some(Decision { object: Ok(i), card, surround_texture, .. }) = by_card(cfg, cutout, robot, dets, of, None)? {
            robot.crop(cfg, &card_region(&dets.boxes[i], card.as_ref()))?;
            // The cutout's matches on other boxes are the decision's
            // second witness (`matches_point_elsewhere`; a card missed is
            // sought where the matches are asked, as in `with_matches`).
            let missed_of = if surround_texture.is_none() { of.as_slice() } else { &[] };
            return describe_witness_crops(cfg, cutout, robot, dets, i, card.as_ref(), missed_of);
        }
    }
    Ok(())
}

fn decide(cfg: &MatcherConfig, cutout: &Cutout, allowed: &[String], robot: &RobotView, dets: &Detections, exclude: Option<usize>) -> Result<Decision, MatchError> {
    if dets.boxes.is_empty() {
        return Ok(Decision::reject("no objects detected in the robot's view".into(), None));
    }
    if cutout.len() < cfg.min_matches {
        return Ok(Decision::reject(format!("cutout has {} keypoints", cutout.len()), None));
    }
    let candidates = candidates(dets, allowed, exclude);
    let mut why = format!("no robot box of class {allowed:?}");
    if !candidates.is_empty() {
        let d = comparative(cfg, cutout, robot, dets, &candidates)?;
        if d.object.is_ok() || !cfg.in_the_wild {
            return Ok(d);
        }
        why = d.object.clone().unwrap_err();
    }
    if !cfg.in_the_wild {
        return Ok(Decision::reject(why, Some(MatchMethod::Comparative)));
    }
    let d = in_the_wild(cfg, cutout, allowed, robot, dets, exclude)?;
    Ok(match d.object {
        Ok(_) => d,
        Err(e) => Decision { object: Err(format!("{why}; in the wild: {e}")), ..d },
    })
}

fn score(cfg: &MatcherConfig, good: usize, inliers: usize) -> f64 {
    match cfg.verification {
        Verification::None => good as f64,
        Verification::Homography | Verification::Fundamental => inliers as f64,
    }
}

/// Whether the surround check applies to this cutout: on, and a card.
fn checks_surround(cfg: &MatcherConfig, cutout: &Cutout) -> bool {
    cfg.surround_max_distance > 0.0 && cutout.card.is_some()
}

/// Inliers a box needs for this cutout.
fn min_inliers(cfg: &MatcherConfig, cutout: &Cutout) -> usize {
    if checks_surround(cfg, cutout) { cfg.surround_min_inliers } else { cfg.min_inliers }
}

fn passes(cfg: &MatcherConfig, cutout: &Cutout, good: usize, inliers: usize, object_inliers: usize) -> bool {
    good >= cfg.min_matches && (cfg.verification == Verification::None || (inliers >= min_inliers(cfg, cutout) && object_inliers >= cfg.min_object_inliers))
}

/// The cutout's matches on one box's crop: ratio-test matches, their
/// pairs (cutout, robot pixels) and their verification.
struct OnBox {
    good: usize,
    pairs: (Vec<(f32, f32)>, Vec<(f32, f32)>),
    inliers: usize,
    on_object: usize,
    h: Option<[f64; 9]>,
}

/// [`OnBox`] for box `i`; None where it is too small to match.
fn matches_on(cfg: &MatcherConfig, cutout: &Cutout, robot: &RobotView, dets: &Detections, i: usize) -> Result<Option<OnBox>, MatchError> {
    let crop = robot.crop(cfg, &dets.boxes[i])?;
    let Some((f, x0, y0)) = crop.as_ref() else { return Ok(None) };
    let good = ratio_matches(cfg.matcher, cfg.detector, &cutout.features, f, cfg.ratio)?;
    let (a, b) = pairs(&cutout.features, f, &good, *x0, *y0)?;
    let (inliers, on_object, h) = verify(cfg, cutout, robot, &a, &b)?;
    Ok(Some(OnBox { good: good.len(), pairs: (a, b), inliers, on_object, h }))
}

fn comparative(cfg: &MatcherConfig, cutout: &Cutout, robot: &RobotView, dets: &Detections, candidates: &[usize]) -> Result<Decision, MatchError> {
    let method = Some(MatchMethod::Comparative);
    // A card found by its frame, showing the cutout's pictogram, decides
    // over the matches' placement: 4–8 matches on a 40 px card place it
    // off the card (docs/matcher.md). Its box still needs the paper's
    // matches.
    if let Some(d) = by_card(cfg, cutout, robot, dets, candidates, method)? {
        return with_matches(cfg, cutout, robot, dets, d, candidates);
    }
    let mut best: Option<(usize, f64, OnBox)> = None;
    for &i in candidates {
        let Some(m) = matches_on(cfg, cutout, robot, dets, i)? else { continue };
        let s = score(cfg, m.good, m.inliers);
        // Ties go to the earlier box: deterministic.
        if best.as_ref().is_none_or(|b| s > b.1) {
            best = Some((i, s, m));
        }
    }
    let Some((i, s, OnBox { good, pairs, inliers, on_object, h })) = best else {
        return Ok(Decision::reject("every allowed robot box is too small to match".into(), method));
    };
    // The best box only: a runner-up is never promoted when it fails.
    let object = if passes(cfg, cutout, good, inliers, on_object) {
        surround_ok(cfg, cutout, robot, h.as_ref(), &pairs.0, &pairs.1)?.and_then(|()| card_owned_alone_by(cfg, cutout, h.as_ref(), dets, i)).map(|()| i)
    } else {
        Err(format!("best box has {good} matches, {inliers} inliers, {on_object} off the pictogram (need {}, {}, {})", cfg.min_matches, min_inliers(cfg, cutout), cfg.min_object_inliers))
    };
    // The card for the localizer only where the homography places it: a
    // similarity is close enough to compare the surround's colours, not to
    // cut the card's depth points out (it was ~12 px off on SU1's cup).
    let card = object.as_ref().ok().and_then(|_| card_in_robot(cutout, h.as_ref()));
    Ok(Decision { object, method, good_matches: good as u32, inliers: inliers as u32, score: s, card, surround_texture: None })
}

/// The homography must place the cutout's card, and on the chosen box (of
/// all boxes, the one it overlaps most): the cutout also shows the card's
/// neighbours, and matches on a neighbour — whose own object the robot may
/// see while it does not see the one looked at — place the card off it.
fn card_owned_by(cutout: &Cutout, h: Option<&[f64; 9]>, dets: &Detections, i: usize) -> Result<(), String> {
    if cutout.card.is_none() {
        return Ok(()); // a secondary object's cutout: no card to place
    }
    let Some(q) = card_in_robot(cutout, h) else { return Err(format!("the matches on box {i} do not place the card")) };
    match owner(dets, &q.map(|p| (p[0], p[1]))) {
        Some(owner) if owner == i => Ok(()),
        Some(owner) => Err(format!("the matches are on box {i} but place the card on box {owner}")),
        None => Err(format!("the matches are on box {i} but place the card on no box")),
    }
}

/// [`card_owned_by`], and by box `i` alone ([`contested`]): the object to
/// send.
fn card_owned_alone_by(cfg: &MatcherConfig, cutout: &Cutout, h: Option<&[f64; 9]>, dets: &Detections, i: usize) -> Result<(), String> {
    card_owned_by(cutout, h, dets, i)?;
    match card_in_robot(cutout, h) {
        Some(q) if cutout.card.is_some() => contested(cfg, dets, &q.map(|p| (p[0], p[1])), i).map_or(Ok(()), |why| Err(format!("the matches place the card where {why}"))),
        _ => Ok(()),
    }
}

/// A card decision held to the paper's rule: ≥ `card_min_matches` ratio-test
/// matches between the cutout and the chosen box, grown to hold its card
/// (the cutout holds the card and its object; a fork's card stands half
/// out of the fork's box). And the cutout's matches must not point to
/// another box of `of` whose card the frame finder missed, nor verify on
/// another box and place it on a card found there
/// ([`matches_point_elsewhere`]).
fn with_matches(cfg: &MatcherConfig, cutout: &Cutout, robot: &RobotView, dets: &Detections, d: Decision, of: &[usize]) -> Result<Decision, MatchError> {
    let Ok(i) = d.object else { return Ok(d) };
    let good = match robot.crop(cfg, &card_region(&dets.boxes[i], d.card.as_ref()))?.as_ref() {
        Some((f, _, _)) => ratio_matches(cfg.matcher, cfg.detector, &cutout.features, f, cfg.ratio)?.len(),
        None => 0,
    };
    // Where the object around the card named it, its matches are recorded, not asked.
    let asked = d.surround_texture.is_none();
    if asked && good < cfg.card_min_matches {
        return Ok(Decision { object: Err(format!("the card found by its frame is on a box with {good} matches (need {})", cfg.card_min_matches)), good_matches: good as u32, card: None, ..d });
    }
    if asked && let Some(why) = doubtful_card_unconfirmed(cfg, cutout, robot, dets, i, d.card.as_ref())? {
        return Ok(Decision { object: Err(format!("the card found by its frame is on box {i}, but {why}")), good_matches: good as u32, card: None, ..d });
    }
    // A card missed elsewhere is sought only where the matches were asked.
    let missed_of = if asked { of } else { &[] };
    if let Some(why) = matches_point_elsewhere(cfg, cutout, robot, dets, i, d.card.as_ref(), missed_of)? {
        return Ok(Decision { object: Err(format!("the card found by its frame is on box {i}, but {why}")), good_matches: good as u32, card: None, ..d });
    }
    Ok(Decision { good_matches: good as u32, ..d })
}

/// A card decision for a box whose class the task does not take, held to
/// the comparative rule: the cutout's features verified on that box, off
/// the card too. The same card sits on several objects; the one the robot
/// sees may be on another object than the one looked at (a box the task
/// takes, refused), and only the object's own features tell.
pub fn object_confirms(cfg: &MatcherConfig, cutout: &Cutout, robot: &RobotView, dets: &Detections, i: usize, d: Decision) -> Result<Decision, MatchError> {
    let (good, inliers, on_object, h) = match matches_on(cfg, cutout, robot, dets, i)? {
        Some(m) => (m.good, m.inliers, m.on_object, m.h),
        None => (0, 0, 0, None),
    };
    if cfg.verification != Verification::None && passes(cfg, cutout, good, inliers, on_object) {
        // The cutout shows the card's neighbours too: matches on one of
        // them place the card off it.
        return Ok(match card_owned_by(cutout, h.as_ref(), dets, i) {
            Ok(()) => Decision { inliers: inliers as u32, ..d },
            Err(e) => Decision {
                object: Err(format!("the card found by its frame is on a {} (box {i}), which the task does not take while boxes it takes are in view; its own features: {e}", dets.boxes[i].label)),
                card: None,
                ..d
            },
        });
    }
    Ok(Decision {
        object: Err(format!(
            "the card found by its frame is on a {} (box {i}), which the task does not take while boxes it takes are in view, and the object's own features do not confirm it: {good} matches, {inliers} inliers, {on_object} off the pictogram (need {}, {}, {})",
            dets.boxes[i].label,
            cfg.min_matches,
            min_inliers(cfg, cutout),
            cfg.min_object_inliers
        )),
        card: None,
        ..d
    })
}

/// Box `b` grown to hold its card (robot corners), where one was found.
fn card_region(b: &BoundingBox, card: Option<&[[f32; 2]; 4]>) -> BoundingBox {
    let Some(q) = card else { return b.clone() };
    let (qx0, qy0, qx1, qy1) = card::bounds(&q.map(|p| (p[0], p[1])));
    let (x0, y0, x1, y1) = (qx0.min(b.x), qy0.min(b.y), qx1.max(b.x + b.width), qy1.max(b.y + b.height));
    BoundingBox { x: x0, y: y0, width: x1 - x0, height: y1 - y0, ..b.clone() }
}

#[cfg(test)]
mod tests;
