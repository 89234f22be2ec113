//! Two witnesses of where the card looked at is: the card found by its
//! frame (its face and surround chose it) and the cutout's own matches,
//! verified on a box and placing the cutout's card there. Where they name
//! two cards on two objects, one of them is wrong, and which is not known.

use super::*;

/// Why the card chosen by its frame on box `chosen` is not sent, where the
/// cutout's matches point to another box: to one of `of` whose card the
/// frame finder missed, or to another card found by its frame. None where
/// the cutout has no card or nothing is verified.
pub(super) fn matches_point_elsewhere(
    cfg: &MatcherConfig,
    cutout: &Cutout,
    robot: &RobotView,
    dets: &Detections,
    chosen: usize,
    card: Option<&[[f32; 2]; 4]>,
    of: &[usize],
) -> Result<Option<String>, MatchError> {
    if cutout.card.is_none() || cfg.verification == Verification::None {
        return Ok(None);
    }
    if let Some(why) = card_placed_elsewhere(cfg, cutout, robot, dets, chosen, card, of)? {
        return Ok(Some(why));
    }
    matches_place_card_elsewhere(cfg, cutout, robot, dets, chosen, card)
}

/// Box `j` other than `chosen` (and not a second box holding its `card`)
/// where the cutout's matches pass the paper's test whole, verified and
/// some off the card (every card has the same frame: matches on the frame
/// alone verify on any card), with at least as many inliers as on the
/// chosen box, and place the cutout's card on a card found there by its
/// frame, whatever that card's face — unless the chosen card's own
/// surround says clearly it is the one: `card_margin` inside
/// `card_max_surround`, and `card_margin` nearer than that card's. The
/// card chosen by its frame may be another object's card alike, the one
/// looked at seen too poorly by the robot to be its rival (a false match
/// on 9800004, then of the report range, now random-scenes-seen-7: a look
/// at a hairbrush's "place" card chosen on a book's, surround 0.40; the
/// hairbrush's own card at a face of 0.20 and a surround of 0.14, the
/// matches placing the card on it with 33 inliers against the book's 7; a
/// false send on random-scenes-seen-6 9700020, its card's surround 0.37).
/// The matches alone are a poor
/// witness at the robot's 35 px cards: right choices with surrounds of
/// 0.06–0.24 were outnumbered 8–16 inliers to 4–12 (SU1, the tune range).
/// Why, where one is.
fn matches_place_card_elsewhere(cfg: &MatcherConfig, cutout: &Cutout, robot: &RobotView, dets: &Detections, chosen: usize, card: Option<&[[f32; 2]; 4]>) -> Result<Option<String>, MatchError> {
    let chosen_quad = card.map(|q| q.map(|p| (p[0], p[1])));
    let holds = |j: usize| chosen_quad.is_some_and(|q| holds_card(&dets.boxes[j], &q));
    let mut own_inliers = None;
    for j in (0..dets.boxes.len()).filter(|&j| j != chosen && !holds(j)) {
        // The cards found on box j by their frame, the chosen one aside:
        // where there is none, the matches have nowhere there to place the
        // card, and box j's crop is never described (AKAZE on each box is
        // the rule's cost).
        let on_j = other_cards_on(cfg, cutout, robot, dets, j, chosen_quad.as_ref())?;
        if on_j.is_empty() {
            continue;
        }
        let Some(OnBox { inliers, on_object, h: Some(h), .. }) = matches_on(cfg, cutout, robot, dets, j)?.filter(|m| passes(cfg, cutout, m.good, m.inliers, m.on_object)) else { continue };
        let own = match own_inliers {
            Some(n) => n,
            None => *own_inliers.insert(matches_on(cfg, cutout, robot, dets, chosen)?.map_or(0, |m| m.inliers)),
        };
        if inliers < own {
            continue; // the matches too say the chosen box, more strongly
        }
        let Some(placed) = card_in_robot(cutout, Some(&h)).map(|p| p.map(|c| (c[0], c[1]))) else { continue };
        let Some(q) = on_j.iter().find(|q| same_place(&placed, q)).copied() else { continue };
        // The chosen card stands where its own surround says so clearly:
        // well inside the limit, and clearly nearer the cutout's than the
        // matches' card (one not measured counts as alike).
        let (chosen_d, placed_d) = (chosen_quad.map_or(Ok(None), |c| surround_by_frame(cfg, cutout, robot, &c))?, surround_by_frame(cfg, cutout, robot, &q)?.unwrap_or(0.0));
        if chosen_d.is_some_and(|d| d <= cfg.card_max_surround - cfg.card_margin && placed_d - d >= cfg.card_margin) {
            continue;
        }
        let (x, y) = centre_of(&q);
        let chosen_d = chosen_d.map_or_else(|| "not measured".to_string(), |d| format!("{d:.2}"));
        return Ok(Some(format!(
            "the cutout's matches verify on box {j} ({inliers} inliers, {on_object} off the card; {own} on box {chosen}) and place its card on the card found there by its frame at ({x:.0}, {y:.0}), its surround {placed_d:.2} against the chosen card's {chosen_d} (need the chosen ≤ {:.2} and {:.2} nearer)",
            cfg.card_max_surround - cfg.card_margin,
            cfg.card_margin
        )));
    }
    Ok(None)
}

/// Why the card chosen by its frame on box `chosen` is not sent where its
/// surround is in doubt — over `card_sure_surround`, though within
/// `card_max_surround` — and its object does not confirm it: the cutout's
/// matches fail the paper's test on its box. The card looked at may be
/// hidden from the robot, and this one another object's card alike (14 of
/// 16 wrong objects on the report range 9900000–, now
/// random-scenes-seen-8: a tea box's "place" card hidden behind a lamp,
/// the water bottle's chosen at 0.30–0.36 with at most 4 inliers on the
/// bottle; a spoon's card unseen, a plate's chosen at 0.26–0.39 with 2–8
/// matches on the plate). None where the surround settles it or the
/// object agrees.
pub(super) fn doubtful_card_unconfirmed(cfg: &MatcherConfig, cutout: &Cutout, robot: &RobotView, dets: &Detections, chosen: usize, card: Option<&[[f32; 2]; 4]>) -> Result<Option<String>, MatchError> {
    if cutout.card.is_none() || cfg.verification == Verification::None {
        return Ok(None);
    }
    let chosen_d = match card {
        Some(c) => measured_surround(robot, c).map_or_else(|| surround_by_frame(cfg, cutout, robot, &c.map(|p| (p[0], p[1]))), |d| Ok(Some(d)))?,
        None => None,
    };
    if chosen_d.is_some_and(|d| d <= cfg.card_sure_surround) {
        return Ok(None);
    }
    let (good, inliers, on_object) = matches_on(cfg, cutout, robot, dets, chosen)?.map_or((0, 0, 0), |m| (m.good, m.inliers, m.on_object));
    if passes(cfg, cutout, good, inliers, on_object) {
        return Ok(None);
    }
    let d = chosen_d.map_or_else(|| "not measured".to_string(), |d| format!("{d:.2}"));
    Ok(Some(format!(
        "its surround {d} is in doubt (over {:.2}) and its object does not confirm it: {good} matches, {inliers} inliers, {on_object} off the card on its box (need {}, {}, {})",
        cfg.card_sure_surround,
        cfg.min_matches,
        min_inliers(cfg, cutout),
        cfg.min_object_inliers
    )))
}

/// The cards found by their frame on box `j` (near it, or anywhere in the
/// image, and of all boxes its own), but the one at `chosen`'s place.
fn other_cards_on(cfg: &MatcherConfig, cutout: &Cutout, robot: &RobotView, dets: &Detections, j: usize, chosen: Option<&card::Quad>) -> Result<Vec<card::Quad>, MatchError> {
    let framed: Vec<card::Quad> = framed_cards(cfg, cutout, robot, dets, &[j])?.iter().map(FramedCard::quad).collect();
    Ok(framed.iter().chain(robot.all_cards()?.iter()).filter(|q| owner(dets, q) == Some(j) && chosen.is_none_or(|c| !same_place(c, q))).copied().collect())
}

/// Describes, into `robot`'s caches, the crops [`matches_point_elsewhere`]
/// may match the cutout on where box `chosen` (its card at `card`)
/// decides: the chosen box, the boxes of `of` (where a card missed is
/// sought) and every other box carrying a card of its own. Run beside the
/// cutout's features, while they are detected.
pub(super) fn describe_witness_crops(cfg: &MatcherConfig, cutout: &Cutout, robot: &RobotView, dets: &Detections, chosen: usize, card: Option<&[[f32; 2]; 4]>, of: &[usize]) -> Result<(), MatchError> {
    let chosen_quad = card.map(|q| q.map(|p| (p[0], p[1])));
    robot.crop(cfg, &dets.boxes[chosen])?;
    for j in (0..dets.boxes.len()).filter(|&j| j != chosen && chosen_quad.is_none_or(|q| !holds_card(&dets.boxes[j], &q))) {
        if of.contains(&j) || !other_cards_on(cfg, cutout, robot, dets, j, chosen_quad.as_ref())?.is_empty() {
            robot.crop(cfg, &dets.boxes[j])?;
        }
    }
    Ok(())
}

/// The surround distance of a card found by its frame, placed at its best
/// turn against the cutout's card; None where it is not measured.
fn surround_by_frame(cfg: &MatcherConfig, cutout: &Cutout, robot: &RobotView, q: &card::Quad) -> Result<Option<f64>, MatchError> {
    let (Some(cq), Some(bgr)) = (cutout.card_quad, robot.colour) else { return Ok(None) };
    let Some((_, _, h)) = best_turn(cutout, robot, &cq, q)? else { return Ok(None) };
    Ok(surround_distance(cfg, cutout, bgr, &h)?.ok())
}

/// A box of `of` other than `chosen` and not holding its `card`, with no card found by its frame,
/// where the cutout's matches say the card looked at may be: the frame
/// finder missed a card there (a fork's, low at its foot), and the one
/// looked at may be that one. Why, where one is.
///
/// Either the matches verify there (≥ `min_inliers`) and place a card
/// showing the cutout's pictogram; or they verify there at all (≥
/// `surround_min_inliers`) while on the chosen box none lies off its card
/// (< `min_object_inliers`): the card matches, its object does not.
fn card_placed_elsewhere(cfg: &MatcherConfig, cutout: &Cutout, robot: &RobotView, dets: &Detections, chosen: usize, card: Option<&[[f32; 2]; 4]>, of: &[usize]) -> Result<Option<String>, MatchError> {
    // A box that holds the deciding card is a second box on the chosen
    // object, not one where the frame finder missed a card: the cutout's
    // matches on it are that card's and its object's.
    let holds = |j: usize| card.is_some_and(|q| holds_card(&dets.boxes[j], &q.map(|p| (p[0], p[1]))));
    let mut chosen_on_object = None;
    for &j in of.iter().filter(|&&j| j != chosen && !holds(j)) {
        // A card found in the box, whichever box it was read for (a
        // trained detector's second box on an object, of another class,
        // shares its card with the first).
        if !framed_cards(cfg, cutout, robot, dets, &[j])?.is_empty() || robot.all_cards()?.iter().any(|q| holds_card(&dets.boxes[j], q)) {
            // Its card was found and read: a rival (weighed by its
            // surround) or another pictogram, whose frame alone gives the
            // cutout's matches a placement of their own.
            continue;
        }
        let Some(OnBox { inliers, h, .. }) = matches_on(cfg, cutout, robot, dets, j)?.filter(|m| m.inliers >= cfg.surround_min_inliers.min(cfg.min_inliers)) else { continue };
        if let Some(h) = h.filter(|h| inliers >= cfg.min_inliers && card_owned_by(cutout, Some(h), dets, j).is_ok())
            // Every card's frame gives the matches a placement: the placed
            // card must also show the cutout's pictogram (the face rule's
            // threshold; a flat square there is no card showing it).
            && let Ok(face) = icon_correlation(cutout, &robot.gray, &h)?
            && face >= cfg.icon_min_correlation
        {
            return Ok(Some(format!("the cutout's matches place its card on box {j} ({inliers} inliers, face {face:.2}), where no card was found by its frame")));
        }
        let on_object = match chosen_on_object {
            Some(n) => n,
            None => *chosen_on_object.insert(matches_on(cfg, cutout, robot, dets, chosen)?.map_or(0, |m| m.on_object)),
        };
        if on_object < cfg.min_object_inliers {
            return Ok(Some(format!("the cutout's matches verify on box {j} ({inliers} inliers), where no card was found by its frame, and none lies off the card on box {chosen} ({on_object})")));
        }
    }
    Ok(None)
}

/// Why not, where the matches place the cutout's card (homography
/// `placed`) on a card found by its frame that does not show the cutout's
/// pictogram (face under `card_other_face`): placed exactly by its own frame,
/// that card's face says more than the 8×8 check at the matches' placement,
/// which takes pictograms of a similar shape for the same one. A twin
/// carrying another task's card is matched as well as the one looked at
/// (a false send on a generated table: two tea boxes alike, "pick" on one,
/// "place" on the other; the matches chose the other box). Where the
/// cutout's own card frame was not found, its pictogram box stands in for
/// it, less exactly: a face under `card_rival_face` then.
pub(super) fn other_card_where_placed(cfg: &MatcherConfig, cutout: &Cutout, robot: &RobotView, placed: &[f64; 9]) -> Result<Option<String>, MatchError> {
    let (Some(cq), Some(p)) = (card_corners(cutout), card_in_robot(cutout, Some(placed))) else { return Ok(None) };
    if cfg.card_min_face <= 0.0 {
        return Ok(None);
    }
    let min_face = if cutout.card_quad.is_some() { cfg.card_other_face } else { cfg.card_rival_face };
    let p = p.map(|c| (c[0], c[1]));
    for q in robot.all_cards()?.iter().filter(|q| same_place(&p, q)) {
        let (qx, qy) = centre_of(q);
        let face = best_turn(cutout, robot, &cq, q)?.map_or(f64::NEG_INFINITY, |b| b.0);
        if face < min_face {
            return Ok(Some(format!("the matches place the card on a card found by its frame at ({qx:.0}, {qy:.0}) that shows another pictogram (face {face:.2}, need {min_face:.2})")));
        }
    }
    Ok(None)
}
