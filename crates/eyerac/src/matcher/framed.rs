//! Cards found by their frame in the robot's view: which boxes carry a card
//! showing the cutout's pictogram, the one whose surround is the cutout's,
//! and the rivals (another card alike, a twin whose card the robot cannot
//! see) that stop it deciding.

use opencv::core::Rect;

use super::surround::*;
use super::*;

/// A card found by its frame on a robot box, turned as its pictogram
/// correlates best with the cutout's: the evidence that box carries the
/// card the user looked at.
#[derive(Debug, Clone)]
pub(super) struct FramedCard {
    object: usize,
    /// Corners in the robot image, turned to match the cutout's card.
    quad: card::Quad,
    face: f64,
    surround: Result<f64, String>,
    /// Its surround texture against the cutout's (`surround_texture`).
    texture: Option<SurroundTexture>,
}

pub(super) use card::{centre_of, side_of};

impl FramedCard {
    pub(super) fn quad(&self) -> card::Quad {
        self.quad
    }
}

/// The surround distance `framed_cards` measured for the card at `quad`
/// (as a decision carries it), where it measured one: a decision's card
/// is not measured twice.
pub(super) fn measured_surround(robot: &RobotView, quad: &[[f32; 2]; 4]) -> Option<f64> {
    let q = quad.map(|p| (p[0], p[1]));
    robot.framed.borrow().values().flatten().find(|c| c.quad == q).and_then(|c| c.surround.as_ref().ok().copied())
}

/// Whether box `b` holds the card `q` (its centre): a second box on the
/// card's object (a trained detector's duplicate of another class, or a
/// box around it) rather than another object.
pub(super) fn holds_card(b: &BoundingBox, q: &card::Quad) -> bool {
    let (cx, cy) = centre_of(q);
    cx >= b.x && cx <= b.x + b.width && cy >= b.y && cy <= b.y + b.height
}

/// The card's best turn against the cutout's card: (face correlation,
/// turned quad, cutout → robot homography).
pub(super) fn best_turn(cutout: &Cutout, robot: &RobotView, cq: &card::Quad, q: &card::Quad) -> Result<Option<(f64, card::Quad, [f64; 9])>, MatchError> {
    // Both cards' corners: a view serves one cutout, but the key says so.
    let key: [u32; 16] = std::array::from_fn(|k| {
        let p = if k < 8 { cq[k / 2] } else { q[(k - 8) / 2] };
        if k % 2 == 0 { p.0 } else { p.1 }.to_bits()
    });
    if let Some(t) = robot.turns.borrow().get(&key) {
        return Ok(*t);
    }
    let mut best: Option<(f64, card::Quad, [f64; 9])> = None;
    for turn in 0..4 {
        let rq = card::turned(q, turn);
        let Some(h) = card::perspective(cq, &rq) else { continue };
        if let Ok(face) = icon_correlation(cutout, &robot.gray, &h)?
            && best.as_ref().is_none_or(|b| face > b.0)
        {
            best = Some((face, rq, h));
        }
    }
    robot.turns.borrow_mut().insert(key, best);
    Ok(best)
}

/// Whether two quads are one card: centres within half the larger side.
pub(super) fn same_place(a: &card::Quad, b: &card::Quad) -> bool {
    let ((ax, ay), (bx, by)) = (centre_of(a), centre_of(b));
    (ax - bx).hypot(ay - by) < 0.5 * side_of(a).max(side_of(b))
}

/// The nearest surround distance among the cards alike (same pictogram)
/// anywhere in the image other than `chosen`, whatever box they are on or
/// none: the object the user meant may be one the detector missed, or one
/// whose card lies outside the box searched. Alike from `card_rival_face`:
/// the card looked at may be seen worse than the chosen one. A rival whose
/// surround cannot be measured counts as alike (0).
pub(super) fn nearest_rival(cfg: &MatcherConfig, cutout: &Cutout, robot: &RobotView, chosen: &card::Quad, ruled_out: Option<&card::Quad>) -> Result<Option<((f32, f32), f64)>, MatchError> {
    let (Some(cq), Some(bgr)) = (cutout.card_quad, robot.colour) else { return Ok(None) };
    let mut nearest: Option<((f32, f32), f64)> = None;
    // Every card but the chosen one itself and one its object's features ruled out.
    for q in robot.all_cards()?.iter().filter(|q| !same_place(chosen, q) && ruled_out.is_none_or(|r| !same_place(r, q))) {
        let (qx, qy) = centre_of(q);
        let Some((face, _, h)) = best_turn(cutout, robot, &cq, q)? else { continue };
        if face < cfg.card_rival_face {
            continue;
        }
        let d = surround_distance(cfg, cutout, bgr, &h)?.unwrap_or(0.0);
        if nearest.is_none_or(|n| d < n.1) {
            nearest = Some(((qx, qy), d));
        }
    }
    Ok(nearest)
}

/// The box a card belongs to: of all boxes, the one it overlaps most (ties
/// to the earlier box); None on no box.
pub(super) fn owner(dets: &Detections, q: &card::Quad) -> Option<usize> {
    let overlaps: Vec<f32> = dets.boxes.iter().map(|b| overlap(q, b)).collect();
    (0..overlaps.len()).filter(|&j| overlaps[j] > 0.0).max_by(|&a, &b| overlaps[a].total_cmp(&overlaps[b]).then(b.cmp(&a)))
}

/// Another box claiming card `q` nearly as much as its owner `i` does (at
/// least `card_contest_share` of its overlap), and not a second box of
/// `i`'s object (one whose IoU with `i` is 0.5 or more): why, where one
/// does.
pub(super) fn contested(cfg: &MatcherConfig, dets: &Detections, q: &card::Quad, i: usize) -> Option<String> {
    if cfg.card_contest_share <= 0.0 {
        return None;
    }
    let own = overlap(q, &dets.boxes[i]);
    (0..dets.boxes.len())
        .filter(|&j| j != i && dets.boxes[i].iou(&dets.boxes[j]) < 0.5)
        .map(|j| (j, overlap(q, &dets.boxes[j])))
        .filter(|&(_, o)| o > 0.0 && o >= cfg.card_contest_share * own)
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(j, o)| format!("the card lies on box {i} and box {j} alike ({own:.0} and {o:.0} px² of it): which object carries it is not known"))
}

/// How far around a box its card is sought, in box sizes: a card stuck at
/// an object's foot (the fork's) reaches out of the object's box.
pub(super) const CARD_SEARCH_GROWTH: f32 = 0.35;

pub(super) fn grown(b: &BoundingBox, g: f32) -> Rect {
    let g = g * b.width.max(b.height);
    Rect::new((b.x - g).floor() as i32, (b.y - g).floor() as i32, (b.width + 2.0 * g).ceil() as i32, (b.height + 2.0 * g).ceil() as i32)
}

/// The cards found by their frame around robot box `b` (the search of
/// every box the task takes).
pub fn cards_near_box(gray: &opencv::core::Mat, b: &BoundingBox) -> Result<Vec<card::Quad>, MatchError> {
    let around = grown(b, CARD_SEARCH_GROWTH);
    let found = card::find_cards_tiled(gray, around)?;
    if !found.is_empty() {
        return Ok(found);
    }
    card::find_cards_tiled_by(gray, around, card::Ink::Closed)
}

/// Overlap of a quad's bounds with a box, px².
pub(super) fn overlap(q: &card::Quad, b: &BoundingBox) -> f32 {
    let (x0, y0, x1, y1) = card::bounds(q);
    let w = (x1.min(b.x + b.width) - x0.max(b.x)).max(0.0);
    let h = (y1.min(b.y + b.height) - y0.max(b.y)).max(0.0);
    w * h
}

/// The framed cards of boxes `of`: each card found near a box and
/// belonging to it (of all boxes, it overlaps this one most), at its best
/// turn, with its surround distance.
pub(super) fn framed_cards(cfg: &MatcherConfig, cutout: &Cutout, robot: &RobotView, dets: &Detections, of: &[usize]) -> Result<Vec<FramedCard>, MatchError> {
    let (Some(cq), Some(bgr)) = (cutout.card_quad, robot.colour) else { return Ok(Vec::new()) };
    let mut out = Vec::new();
    for &i in of {
        if let Some(cards) = robot.framed.borrow().get(&i) {
            out.extend(cards.iter().cloned());
            continue;
        }
        let mut cards = Vec::new();
        for q in cards_near_box(&robot.gray, &dets.boxes[i])? {
            // A card on no box belongs to none.
            if owner(dets, &q) != Some(i) {
                continue;
            }
            if let Some((face, quad, h)) = best_turn(cutout, robot, &cq, &q)? {
                let texture = if cfg.card_texture_min > 0.0 { surround_texture(cutout, &robot.gray, &h)? } else { None };
                cards.push(FramedCard { object: i, quad, face, surround: surround_distance(cfg, cutout, bgr, &h)?, texture });
            }
        }
        out.extend(cards.iter().cloned());
        robot.framed.borrow_mut().insert(i, cards);
    }
    Ok(out)
}

/// The decision by framed cards among boxes `of`, where one shows the
/// cutout's pictogram: the one whose surround is nearest, when near enough
/// and clearly nearer than the next (another object with the same card).
/// None where no card there shows it: the matches decide.
///
/// The surround's texture (`by_texture`) then has its say: where the
/// colours chose a card it names too, that decision stands without the
/// match count; where they chose another, neither is sent; where they
/// refused, the texture's decision (a send, or its own refusal) is the
/// answer. So the texture turns refusals into sends, never one object into
/// another.
pub(super) fn by_card(cfg: &MatcherConfig, cutout: &Cutout, robot: &RobotView, dets: &Detections, of: &[usize], method: Option<MatchMethod>) -> Result<Option<Decision>, MatchError> {
    let Some(by_colour) = by_colours(cfg, cutout, robot, dets, of, method)? else { return Ok(None) };
    let framed = framed_cards(cfg, cutout, robot, dets, of)?;
    let Some(textured) = by_texture(cfg, cutout, robot, dets, &framed, method)? else { return Ok(Some(by_colour)) };
    Ok(Some(match (by_colour.object.as_ref().ok().copied(), textured.object.as_ref().ok().copied()) {
        (Some(i), Some(j)) if i == j => Decision { surround_texture: textured.surround_texture, ..by_colour },
        (Some(i), Some(j)) => Decision { object: Err(format!("the card's surround colours choose box {i}, its texture box {j}")), card: None, ..by_colour },
        _ => textured,
    }))
}

/// The decision by framed cards' faces and surround colours alone.
fn by_colours(cfg: &MatcherConfig, cutout: &Cutout, robot: &RobotView, dets: &Detections, of: &[usize], method: Option<MatchMethod>) -> Result<Option<Decision>, MatchError> {
    if cfg.card_min_face <= 0.0 || !checks_surround(cfg, cutout) {
        return Ok(None);
    }
    let framed = framed_cards(cfg, cutout, robot, dets, of)?;
    // Unmeasured surrounds sort last: never chosen, never hiding a rival.
    let key = |c: &FramedCard| c.surround.as_ref().map_or(f64::INFINITY, |d| *d);
    // The card of nearest surround from `min_face`, other than those `not`.
    let nearest = |min_face: f64, not: &[&FramedCard]| framed.iter().filter(|c| c.face >= min_face && !not.iter().any(|n| std::ptr::eq(*c, *n))).min_by(|a, b| key(a).total_cmp(&key(b)));
    let Some(best) = nearest(cfg.card_min_face, &[]) else { return Ok(None) };
    let reject = |why: String| Decision { object: Err(why), method, good_matches: 0, inliers: 0, score: best.face, card: None, surround_texture: None };
    let d = match &best.surround {
        Err(e) => return Ok(Some(reject(format!("the card found by its frame: surround not checked: {e}")))),
        Ok(d) => *d,
    };
    if d > cfg.card_max_surround {
        let texture = best.texture.map_or_else(String::new, |t| format!("; texture {:.2}, fine {:.2}", t.whole, t.fine));
        return Ok(Some(reject(format!("the card found by its frame: its surround differs (distance {d:.2}, max {:.2}{texture})", cfg.card_max_surround))));
    }
    if let Some(why) = contested(cfg, dets, &best.quad, best.object) {
        return Ok(Some(reject(format!("the card found by its frame: {why}"))));
    }
    // The next card that may show the cutout's pictogram, seen well or not:
    // two cards alike, unless their objects' own features tell them apart.
    let (best, ruled_out) = match nearest(cfg.card_rival_face, &[best]).filter(|n| key(n) - d < cfg.card_margin) {
        None => (best, None),
        Some(next) => {
            let alike = format!("two cards alike: surround {d:.2} on box {} and {:.2} on box {} (need {:.2} apart)", best.object, key(next), next.object, cfg.card_margin);
            let Some((winner, loser)) = told_apart(cfg, cutout, robot, dets, best, next)? else { return Ok(Some(reject(alike))) };
            // The winner decides as the nearest would have: its face, its
            // surround, its card its box's alone, no third card alike.
            let dw = match winner.surround {
                Ok(dw) if winner.face >= cfg.card_min_face && dw <= cfg.card_max_surround => dw,
                _ => return Ok(Some(reject(alike))),
            };
            // (The nearest's own card was checked above.)
            if !std::ptr::eq(winner, best)
                && let Some(why) = contested(cfg, dets, &winner.quad, winner.object)
            {
                return Ok(Some(reject(format!("the card found by its frame: {why}"))));
            }
            if let Some(third) = nearest(cfg.card_rival_face, &[best, next]).filter(|t| key(t) - dw < cfg.card_margin) {
                return Ok(Some(reject(format!("{alike}, and {:.2} on box {}", key(third), third.object))));
            }
            (winner, Some(loser))
        }
    };
    let d = key(best);
    if let Some(why) = a_twin(cfg, cutout, robot, dets, best)? {
        return Ok(Some(reject(why)));
    }
    // Not only the boxes searched: a card alike anywhere in the view.
    if let Some(((x, y), r)) = nearest_rival(cfg, cutout, robot, &best.quad, ruled_out.map(|c| &c.quad))?.filter(|(_, r)| r - d < cfg.card_margin) {
        return Ok(Some(reject(format!("two cards alike: surround {d:.2} on box {} and {r:.2} on a card at ({x:.0}, {y:.0}) (need {:.2} apart)", best.object, cfg.card_margin))));
    }
    Ok(Some(Decision { object: Ok(best.object), method, good_matches: 0, inliers: 0, score: best.face, card: Some(best.quad.map(|p| [p.0, p.1])), surround_texture: None }))
}

/// The decision by the surround's texture (`card_texture_min`; 0: off):
/// the card of boxes `of` that shows the cutout's pictogram, its surround's
/// colours near enough, and whose surround, rectified by its frame, lines
/// up with the cutout's at least `card_texture_min` (its fine texture
/// `card_texture_fine_min`) — while every other card that may show the
/// pictogram, on a box or anywhere in the view, lines up at least
/// `card_texture_margin` less (one not measured counts as alike) and none
/// has a surround clearly nearer in colour (`card_margin`). The
/// object around the card, seen as the user saw it, names the card: two
/// cards alike on two objects, few matches on a small object, a card the
/// finder missed elsewhere do not stop it; a card two boxes cover alike
/// and a twin whose card the robot does not see still do (what the boxes
/// say is not the texture's to overrule). None where it does not decide:
/// the other card rules decide then, as before.
fn by_texture(cfg: &MatcherConfig, cutout: &Cutout, robot: &RobotView, dets: &Detections, framed: &[FramedCard], method: Option<MatchMethod>) -> Result<Option<Decision>, MatchError> {
    if cfg.card_texture_min <= 0.0 {
        return Ok(None);
    }
    let Some(cq) = cutout.card_quad else { return Ok(None) };
    let chosen = framed
        .iter()
        .filter(|c| c.face >= cfg.card_min_face && c.surround.as_ref().is_ok_and(|d| *d <= cfg.card_max_surround))
        .filter_map(|c| c.texture.map(|t| (c, t)))
        .max_by(|a, b| a.1.whole.total_cmp(&b.1.whole));
    let Some((best, t)) = chosen.filter(|(_, t)| t.whole >= cfg.card_texture_min && t.fine >= cfg.card_texture_fine_min) else { return Ok(None) };
    let alike = |texture: Option<SurroundTexture>| texture.is_none_or(|r| r.whole > t.whole - cfg.card_texture_margin);
    // The colours must not say otherwise: a rival whose surround is clearly
    // nearer (by `card_margin`) keeps the decision from the texture (a look
    // at SU's red cup went to the fork beside it, whose card lined up
    // better while the cup's surround was clearly the nearer).
    let best_d = best.surround.as_ref().map_or(f64::INFINITY, |d| *d);
    let nearer = |surround: &Result<f64, String>| surround.as_ref().is_ok_and(|d| *d < best_d - cfg.card_margin);
    if framed.iter().any(|c| !std::ptr::eq(c, best) && c.face >= cfg.card_rival_face && (alike(c.texture) || nearer(&c.surround))) {
        return Ok(None);
    }
    // Cards anywhere in the view, not only on the boxes searched.
    let Some(bgr) = robot.colour else { return Ok(None) };
    for q in robot.all_cards()?.iter().filter(|q| !same_place(&best.quad, q) && !framed.iter().any(|c| same_place(&c.quad, q))) {
        let Some((face, _, h)) = best_turn(cutout, robot, &cq, q)? else { continue };
        if face >= cfg.card_rival_face && (alike(surround_texture(cutout, &robot.gray, &h)?) || nearer(&surround_distance(cfg, cutout, bgr, &h)?)) {
            return Ok(None);
        }
    }
    // Which object carries the card is the boxes' to say, not its texture's.
    if contested(cfg, dets, &best.quad, best.object).is_some() {
        return Ok(None);
    }
    let decision = |object| Decision { object, method, good_matches: 0, inliers: 0, score: best.face, card: None, surround_texture: Some(t.whole) };
    if let Some(why) = a_twin(cfg, cutout, robot, dets, best)? {
        return Ok(Some(decision(Err(why))));
    }
    Ok(Some(Decision { card: Some(best.quad.map(|p| [p.0, p.1])), ..decision(Ok(best.object)) }))
}

/// A twin of the chosen card's object: another box of its class whose card
/// the robot does not see (a box holding this card is this object's own
/// second box). Two mugs alike on one table differ in nothing the card's
/// surround shows; the one looked at may be the twin whose card is hidden
/// from the robot — and twins' surrounds line up by chance, texture and
/// all (two juice bottles, their cards alike placed: 0.50). Why, where one is.
fn a_twin(cfg: &MatcherConfig, cutout: &Cutout, robot: &RobotView, dets: &Detections, best: &FramedCard) -> Result<Option<String>, MatchError> {
    let class = dets.class_ids.get(best.object).copied();
    for j in (0..dets.boxes.len()).filter(|&j| j != best.object && dets.class_ids.get(j).copied() == class && !holds_card(&dets.boxes[j], &best.quad)) {
        if framed_cards(cfg, cutout, robot, dets, &[j])?.is_empty() {
            let look = match robot.colour {
                Some(bgr) if cfg.twin_min_unlikeness > 0.0 => Some((twin_unlikeness(bgr, dets, best.object, &best.quad, j)?, twin_margin(cfg, cutout, bgr, dets, best.object, &best.quad, j)?)),
                _ => None,
            };
            // Ruled out only by both: unlike the chosen object in the
            // robot's own image, and not nearer the user's view of it.
            if let Some((Some(u), Some(m))) = look
                && u >= cfg.twin_min_unlikeness
                && m >= cfg.twin_min_margin
            {
                continue;
            }
            let alike = match look {
                Some((u, m)) => format!(" and is not told apart by its look (unlike {}, need {:.2}; margin {}, need {:.2})", shown(u), cfg.twin_min_unlikeness, shown(m), cfg.twin_min_margin),
                None => String::new(),
            };
            return Ok(Some(format!("another {} in view (box {j}) shows no card the robot can see{alike}: the one looked at may be that one", dets.boxes[j].label)));
        }
    }
    Ok(None)
}

/// Of two cards alike on two boxes, the one whose object's own features
/// decide (`card_alike_seen_ratio`), and the other: its box passes the
/// paper's test whole, its matches placing the cutout's card on this very
/// card, while the other box, its card seen at least about as large, has
/// fewer than `min_matches`. None where they do not tell them apart.
fn told_apart<'a>(cfg: &MatcherConfig, cutout: &Cutout, robot: &RobotView, dets: &Detections, a: &'a FramedCard, b: &'a FramedCard) -> Result<Option<(&'a FramedCard, &'a FramedCard)>, MatchError> {
    if cfg.card_alike_seen_ratio <= 0.0 || cfg.verification == Verification::None || a.object == b.object {
        return Ok(None);
    }
    // (passes whole, ratio-test matches) of a card's box.
    let verdict = |c: &FramedCard| -> Result<(bool, usize), MatchError> {
        let Some(m) = matches_on(cfg, cutout, robot, dets, c.object)? else { return Ok((false, 0)) };
        let placed_here = card_in_robot(cutout, m.h.as_ref()).is_some_and(|p| same_place(&p.map(|p| (p[0], p[1])), &c.quad));
        Ok((passes(cfg, cutout, m.good, m.inliers, m.on_object) && placed_here && card_owned_by(cutout, m.h.as_ref(), dets, c.object).is_ok(), m.good))
    };
    let (va, vb) = (verdict(a)?, verdict(b)?);
    // Seen size: the side of a square of the card's bounds' area, px.
    let seen = |q: &card::Quad| {
        let (x0, y0, x1, y1) = card::bounds(q);
        ((x1 - x0) * (y1 - y0)).max(0.0).sqrt()
    };
    for (w, l, vw, vl) in [(a, b, va, vb), (b, a, vb, va)] {
        if vw.0 && vl.1 < cfg.min_matches && seen(&l.quad) >= cfg.card_alike_seen_ratio * seen(&w.quad) {
            return Ok(Some((w, l)));
        }
    }
    Ok(None)
}

/// A measure for a reason: two decimals, or "-" where it was not measured.
fn shown(v: Option<f64>) -> String {
    v.map_or_else(|| "-".into(), |v| format!("{v:.2}"))
}
