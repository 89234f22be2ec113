//! Pictogram cards found by their shape. Every framed card (crate::card,
//! the printed sheet) is a white square with one black frame whose inner
//! edge runs at 8.5 % and 91.5 % of the side. That inner edge — a bright
//! quadrilateral enclosed by dark — stays clean whatever the card is stuck
//! on (a dark cup swallows the frame's outer edge, never its inner one), so
//! it places the card exactly where 4–8 matched keypoints on the frame,
//! which every card shares, cannot (they put the card turned by 90° or on
//! the object's stripes; docs/matcher.md).

use opencv::core::{Mat, Point, Point2f, Rect, Size, Vector};
use opencv::imgproc;
use opencv::prelude::*;

use super::features::MatchError;

/// Corners in image pixels, clockwise (y down), the first nearest the
/// region's top-left.
pub type Quad = [(f32, f32); 4];

/// The frame's inner edge, in card sides (crate::card's frame).
pub const FRAME_INNER: (f32, f32) = {
    use crate::card::{FRAME_INSET, FRAME_STROKE};
    let inner = (FRAME_INSET + FRAME_STROKE / 2.0) / 100.0;
    (inner as f32, (1.0 - inner) as f32)
};

/// The card in its own units (sides of 1), clockwise from the top-left.
pub const UNIT: Quad = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)];

/// The smallest card worth finding (image pixels, either side of its inner
/// edge): under this its pictogram cannot be compared either.
const MIN_INNER_PX: f32 = 10.0;

/// Regions are scaled up to this short side first: a 35 px card's frame is
/// 2–3 px wide, too thin to threshold at its native size.
const WORK_PX: f32 = 240.0;

/// The cards in `roi` of an 8-bit gray image: each card's outer quad,
/// extrapolated from its frame's inner edge. Empty where there is none (a
/// card too small, washed out, cut by the region's border, a stop card).
pub fn find_cards(gray: &Mat, roi: Rect) -> Result<Vec<Quad>, MatchError> {
    find_cards_by(gray, roi, Ink::AsThresholded)
}

/// The thresholded ink as found, or closed: gaps in a frame's stroke
/// filled. A frame's rounded corner, blurred (a world frame rendered at
/// half scale and scaled up, dim light), thresholds thin and broken, and
/// the hole inside the frame leaks out through the gap.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Ink {
    AsThresholded,
    Closed,
}

/// The closing's kernel, in work pixels: a gap of up to 3 % of the region's
/// short side (`WORK_PX`), far narrower than the white between a frame and
/// its pictogram.
const CLOSE_PX: i32 = 7;

/// [`find_cards`] with the ink as `ink_as` says.
pub fn find_cards_by(gray: &Mat, roi: Rect, ink_as: Ink) -> Result<Vec<Quad>, MatchError> {
    let r = roi & Rect::new(0, 0, gray.cols(), gray.rows());
    if (r.width as f32) < MIN_INNER_PX || (r.height as f32) < MIN_INNER_PX {
        return Ok(Vec::new());
    }
    let k = (WORK_PX / r.width.min(r.height) as f32).clamp(1.0, 6.0);
    let region = Mat::roi(gray, r)?;
    let mut big = Mat::default();
    imgproc::resize(&region, &mut big, Size::new(0, 0), k as f64, k as f64, imgproc::INTER_LINEAR)?;
    // Dark strokes → 255, against the local mean: lighting varies across a
    // crop, and the card's white is only a few pixels wide at its border.
    let block = ((big.cols().min(big.rows()) / 8) | 1).max(11);
    let mut ink = Mat::default();
    imgproc::adaptive_threshold(&big, &mut ink, 255.0, imgproc::ADAPTIVE_THRESH_MEAN_C, imgproc::THRESH_BINARY_INV, block, 7.0)?;
    if ink_as == Ink::Closed {
        let kernel = imgproc::get_structuring_element_def(imgproc::MORPH_RECT, Size::new(CLOSE_PX, CLOSE_PX))?;
        let thresholded = ink.try_clone()?;
        imgproc::morphology_ex_def(&thresholded, &mut ink, imgproc::MORPH_CLOSE, &kernel)?;
    }
    let mut contours = Vector::<Vector<Point>>::new();
    let mut hierarchy = Vector::<opencv::core::Vec4i>::new();
    imgproc::find_contours_with_hierarchy(&ink, &mut contours, &mut hierarchy, imgproc::RETR_TREE, imgproc::CHAIN_APPROX_SIMPLE, Point::new(0, 0))?;
    let min_side = MIN_INNER_PX * k;
    let mut cards = Vec::new();
    for (i, c) in contours.iter().enumerate() {
        // Holes (bright, inside a dark component) sit at odd depths.
        if depth(&hierarchy, i)? % 2 == 0 {
            continue;
        }
        // Its convex hull: the pictogram's ink where it touches the frame
        // notches the hole, and at 2–3 px a frame's stroke often does.
        let mut hull = Vector::<Point>::new();
        imgproc::convex_hull(&c, &mut hull, false, true)?;
        let Some(inner) = quad_of(&hull, min_side)? else { continue };
        // A card holds its pictogram: ink inside the frame. A bright tile
        // between dark joints holds none.
        if !holds_ink(&contours, &hierarchy, i, &inner)? {
            continue;
        }
        // The frame's inner edge: dark stroke outside, white card inside.
        // (The card's outer edge, a white margin against a darker object,
        // has the stroke inside it instead.)
        if !frame_inside(&big, &inner)? {
            continue;
        }
        let inner = inner.map(|p| (p.0 / k + r.x as f32, p.1 / k + r.y as f32));
        if let Some(card) = card_from_inner(&inner) {
            cards.push(card);
        }
    }
    Ok(cards)
}

/// Tiles a large region is searched in (px) and their stride: a card up to
/// half a tile across lies whole in one tile, and a tile is scaled to
/// `WORK_PX` as a box's region is (a whole image or a near object's box,
/// scaled as one, leaves a small card's frame too thin to find).
const TILE_PX: i32 = 192;
const TILE_STRIDE_PX: i32 = 96;

/// The cards anywhere in an 8-bit gray image, each once.
pub fn find_cards_in_image(gray: &Mat) -> Result<Vec<Quad>, MatchError> {
    find_cards_tiled(gray, Rect::new(0, 0, gray.cols(), gray.rows()))
}

/// The cards in `roi`, each once: in the whole region (a card larger than
/// half a tile) and, where the region is larger than a tile, tile by tile.
pub fn find_cards_tiled(gray: &Mat, roi: Rect) -> Result<Vec<Quad>, MatchError> {
    find_cards_tiled_by(gray, roi, Ink::AsThresholded)
}

/// [`find_cards_tiled`] with the ink as `ink_as` says.
pub fn find_cards_tiled_by(gray: &Mat, roi: Rect, ink_as: Ink) -> Result<Vec<Quad>, MatchError> {
    let r = roi & Rect::new(0, 0, gray.cols(), gray.rows());
    let starts = |from: i32, len: i32| {
        let mut v: Vec<i32> = (0..).map(|k| from + k * TILE_STRIDE_PX).take_while(|&x| x + TILE_PX < from + len).collect();
        v.push(from + (len - TILE_PX).max(0));
        v
    };
    let mut regions = vec![r];
    if r.width > TILE_PX || r.height > TILE_PX {
        for y in starts(r.y, r.height) {
            for x in starts(r.x, r.width) {
                regions.push(Rect::new(x, y, TILE_PX.min(r.width), TILE_PX.min(r.height)));
            }
        }
    }
    let mut found: Vec<Quad> = Vec::new();
    for region in regions {
        for q in find_cards_by(gray, region, ink_as)? {
            let (cx, cy) = centre_of(&q);
            let side = side_of(&q);
            if !found.iter().any(|f| {
                let (fx, fy) = centre_of(f);
                (fx - cx).hypot(fy - cy) < 0.3 * side.max(side_of(f))
            }) {
                found.push(q);
            }
        }
    }
    Ok(found)
}

pub fn centre_of(q: &Quad) -> (f32, f32) {
    (q.iter().map(|p| p.0).sum::<f32>() / 4.0, q.iter().map(|p| p.1).sum::<f32>() / 4.0)
}

/// The longer side of the quad's bounds, px.
pub fn side_of(q: &Quad) -> f32 {
    let (x0, y0, x1, y1) = bounds(q);
    (x1 - x0).max(y1 - y0)
}

/// Where the frame's stroke is sampled, in card sides: across its width,
/// the darkest of these. A thresholded hole's edge lies a pixel or two
/// off the frame's true inner edge, and a 2 px stroke sampled at one
/// depth is often its blurred border.
const STROKE_AT: [f32; 5] = {
    use crate::card::{FRAME_INSET, FRAME_STROKE};
    let (mid, half) = ((FRAME_INSET / 100.0) as f32, (FRAME_STROKE / 200.0) as f32);
    [mid - 0.8 * half, mid - 0.4 * half, mid, mid + 0.4 * half, mid + 0.8 * half]
};
/// Where the card's white is sampled: halfway from the frame's inner edge
/// to where the pictograms start (~20 %).
const WHITE_AT: f32 = (FRAME_INNER.0 + 0.2) / 2.0;

/// Whether `inner` (work pixels) is a frame's inner edge: along its four
/// sides (their middle 60 %, clear of the rounded corners), the card's
/// white just inside is clearly brighter than the stroke just outside.
fn frame_inside(img: &Mat, inner: &Quad) -> Result<bool, MatchError> {
    let (a, b) = FRAME_INNER;
    let Some(h) = perspective(&[(a, a), (b, a), (b, b), (a, b)], inner) else { return Ok(false) };
    let sample = |u: f32, v: f32| -> Result<Option<f32>, MatchError> {
        let Some((x, y)) = apply(&h, (u, v)) else { return Ok(None) };
        let (xi, yi) = (x.round() as i32, y.round() as i32);
        if xi < 0 || yi < 0 || xi >= img.cols() || yi >= img.rows() {
            return Ok(None);
        }
        Ok(Some(*img.at_2d::<u8>(yi, xi)? as f32))
    };
    let (mut stroke, mut white) = (Vec::new(), Vec::new());
    for k in 0..12 {
        let t = 0.2 + 0.6 * k as f32 / 11.0;
        // (u, v) of the point `t` along side `side` at depth `d` into the card.
        let on_side = |side: usize, d: f32| match side {
            0 => (t, d),
            1 => (1.0 - d, t),
            2 => (t, 1.0 - d),
            _ => (d, t),
        };
        for side in 0..4 {
            let mut darkest: Option<f32> = None;
            for d in STROKE_AT {
                let (u, v) = on_side(side, d);
                if let Some(s) = sample(u, v)? {
                    darkest = Some(darkest.map_or(s, |m| m.min(s)));
                }
            }
            stroke.extend(darkest);
            let (u, v) = on_side(side, WHITE_AT);
            white.extend(sample(u, v)?);
        }
    }
    if stroke.len() < 24 || white.len() < 24 {
        return Ok(false);
    }
    let median = |v: &mut Vec<f32>| {
        v.sort_by(f32::total_cmp);
        v[v.len() / 2]
    };
    let (s, w) = (median(&mut stroke), median(&mut white));
    Ok(w - s >= 30.0_f32.max(0.25 * w))
}

/// How many contours enclose contour `i` (RETR_TREE hierarchy).
fn depth(hierarchy: &Vector<opencv::core::Vec4i>, i: usize) -> Result<usize, MatchError> {
    let (mut d, mut at) = (0, hierarchy.get(i)?[3]);
    while at >= 0 {
        d += 1;
        at = hierarchy.get(at as usize)?[3];
    }
    Ok(d)
}

/// Ink covering at least this share of the frame's inside: the pictograms
/// cover 10–40 % of it.
const MIN_INK_SHARE: f64 = 0.04;

/// Whether the hole `i` (a frame's inside, `inner`) holds dark shapes away
/// from its border: its pictogram.
fn holds_ink(contours: &Vector<Vector<Point>>, hierarchy: &Vector<opencv::core::Vec4i>, i: usize, inner: &Quad) -> Result<bool, MatchError> {
    let mut ink = 0.0;
    let mut child = hierarchy.get(i)?[2];
    while child >= 0 {
        ink += imgproc::contour_area(&contours.get(child as usize)?, false)?;
        child = hierarchy.get(child as usize)?[0];
    }
    Ok(ink >= MIN_INK_SHARE * signed_area(inner).abs() as f64)
}

/// A contour as a convex quadrilateral of sides ≥ `min_side` whose shortest
/// side is at least a third of its longest (a card seen at up to ~70°),
/// clockwise from the corner nearest the top-left; None otherwise.
fn quad_of(c: &Vector<Point>, min_side: f32) -> Result<Option<Quad>, MatchError> {
    let perimeter = imgproc::arc_length(c, true)?;
    if (perimeter as f32) < 4.0 * min_side {
        return Ok(None);
    }
    let mut approx = Vector::<Point>::new();
    imgproc::approx_poly_dp(c, &mut approx, 0.05 * perimeter, true)?;
    if approx.len() != 4 || !imgproc::is_contour_convex(&approx)? {
        return Ok(None);
    }
    let mut q: Quad = [(0.0, 0.0); 4];
    for (c, p) in q.iter_mut().zip(approx.iter()) {
        *c = (p.x as f32, p.y as f32);
    }
    if signed_area(&q) < 0.0 {
        q.reverse();
    }
    let sides: Vec<f32> = (0..4).map(|i| (q[(i + 1) % 4].0 - q[i].0).hypot(q[(i + 1) % 4].1 - q[i].1)).collect();
    let (lo, hi) = sides.iter().fold((f32::MAX, 0.0f32), |(lo, hi), &s| (lo.min(s), hi.max(s)));
    if lo < min_side || lo < hi / 3.0 {
        return Ok(None);
    }
    let first = (0..4).min_by(|&a, &b| (q[a].0 + q[a].1).total_cmp(&(q[b].0 + q[b].1))).expect("four corners");
    Ok(Some([q[first], q[(first + 1) % 4], q[(first + 2) % 4], q[(first + 3) % 4]]))
}

/// The card's outer corners from its frame's inner edge (same order), by
/// the perspective of the card's plane; None for a degenerate quad.
fn card_from_inner(inner: &Quad) -> Option<Quad> {
    let (a, b) = FRAME_INNER;
    let h = perspective(&[(a, a), (b, a), (b, b), (a, b)], inner)?;
    let mut out = [(0.0, 0.0); 4];
    for (o, p) in out.iter_mut().zip(UNIT) {
        *o = apply(&h, p)?;
    }
    Some(out)
}

/// The homography (row-major 3×3) taking `from`'s corners to `to`'s.
pub fn perspective(from: &Quad, to: &Quad) -> Option<[f64; 9]> {
    let f: Vector<Point2f> = from.iter().map(|p| Point2f::new(p.0, p.1)).collect();
    let t: Vector<Point2f> = to.iter().map(|p| Point2f::new(p.0, p.1)).collect();
    let m = imgproc::get_perspective_transform(&f, &t, opencv::core::DECOMP_LU).ok()?;
    let mut h = [0.0; 9];
    for (i, v) in h.iter_mut().enumerate() {
        *v = *m.at_2d::<f64>(i as i32 / 3, i as i32 % 3).ok()?;
    }
    h.iter().all(|v| v.is_finite()).then_some(h)
}

/// `h` applied to a point; None at infinity.
pub fn apply(h: &[f64; 9], p: (f32, f32)) -> Option<(f32, f32)> {
    let (x, y) = (p.0 as f64, p.1 as f64);
    let w = h[6] * x + h[7] * y + h[8];
    if w.abs() < 1e-9 {
        return None;
    }
    Some((((h[0] * x + h[1] * y + h[2]) / w) as f32, ((h[3] * x + h[4] * y + h[5]) / w) as f32))
}

/// Signed area (shoelace): positive for corners clockwise on screen (y down).
pub fn signed_area(q: &Quad) -> f32 {
    (0..4).map(|i| q[i].0 * q[(i + 1) % 4].1 - q[(i + 1) % 4].0 * q[i].1).sum::<f32>() / 2.0
}

/// The quad's bounds: (x0, y0, x1, y1).
pub fn bounds(q: &Quad) -> (f32, f32, f32, f32) {
    q.iter().fold((f32::MAX, f32::MAX, f32::MIN, f32::MIN), |(x0, y0, x1, y1), p| (x0.min(p.0), y0.min(p.1), x1.max(p.0), y1.max(p.1)))
}

/// `q`'s corners starting `turn` places on (the card turned by 90° × turn).
pub fn turned(q: &Quad, turn: usize) -> Quad {
    [q[turn % 4], q[(turn + 1) % 4], q[(turn + 2) % 4], q[(turn + 3) % 4]]
}
