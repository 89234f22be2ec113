//! Whether a placed card is the cutout's: its surround (the object around
//! the card, by chromaticity) and its face (the pictogram), with the
//! placement by homography or by a similarity; and the twin's look.

use opencv::core::{Mat, Point2f, Rect, Vector};
use opencv::prelude::*;

use super::*;

/// `q` (clockwise in image coordinates, y down) moved by `h`, or why it
/// is no placement: a degenerate homography, or one that mirrors or folds
/// it (opposite or zero signed area, a non-convex result).
pub(super) fn place_quad(h: &[f64; 9], q: &[(f32, f32); 4]) -> Result<[(f32, f32); 4], String> {
    let mut r = [(0.0, 0.0); 4];
    for (to, from) in r.iter_mut().zip(q) {
        *to = card::apply(h, *from).ok_or("the card's homography is degenerate")?;
    }
    let signed = card::signed_area(&r);
    let turns = (0..4).all(|i| {
        let (a, b, c) = (r[i], r[(i + 1) % 4], r[(i + 2) % 4]);
        (b.0 - a.0) * (c.1 - b.1) - (b.1 - a.1) * (c.0 - b.0) > 0.0
    });
    if signed > 0.0 && turns { Ok(r) } else { Err("the card's homography mirrors or folds it".into()) }
}

/// Where the cutout's card lies in the robot image (TL, TR, BR, BL), when
/// the verified homography places it plausibly — for the localizer, which
/// must not count the card's depth as the object's.
pub(super) fn card_in_robot(cutout: &Cutout, h: Option<&[f64; 9]>) -> Option<[[f32; 2]; 4]> {
    place_quad(h?, &card_corners(cutout)?).ok().map(|r| r.map(|p| [p.0, p.1]))
}

/// The cutout's card corners: its frame where found, else its pictogram box.
pub(super) fn card_corners(cutout: &Cutout) -> Option<card::Quad> {
    let c = cutout.card.as_ref()?;
    Some(cutout.card_quad.unwrap_or([(c.x, c.y), (c.x + c.width, c.y), (c.x + c.width, c.y + c.height), (c.x, c.y + c.height)]))
}

/// Chromaticity histogram of the ring between `outer` and `inner` in a
/// bgr8 image, and its pixel count; only the ring's bounds are converted
/// (a whole 640×480 frame per card took milliseconds).
pub(super) fn ring_histogram(bgr: &Mat, outer: &[(f32, f32); 4], inner: &[(f32, f32); 4]) -> Result<(Mat, i32), MatchError> {
    ring_histogram_by(bgr, outer, inner, ab_histogram)
}

/// As [`ring_histogram`], with `histogram` of the ring's pixels.
fn ring_histogram_by(bgr: &Mat, outer: &[(f32, f32); 4], inner: &[(f32, f32); 4], histogram: fn(&Mat, &Mat) -> Result<(Mat, i32), MatchError>) -> Result<(Mat, i32), MatchError> {
    let (x0, y0, x1, y1) = card::bounds(outer);
    let (x0, y0) = ((x0.floor() as i32).max(0), (y0.floor() as i32).max(0));
    let (x1, y1) = ((x1.ceil() as i32 + 1).min(bgr.cols()), (y1.ceil() as i32 + 1).min(bgr.rows()));
    if x1 <= x0 || y1 <= y0 {
        return Ok((Mat::default(), 0));
    }
    let shift = |q: &[(f32, f32); 4]| q.map(|p| (p.0 - x0 as f32, p.1 - y0 as f32));
    let region = Mat::roi(bgr, Rect::new(x0, y0, x1 - x0, y1 - y0))?;
    histogram(&region.try_clone()?, &ring_mask(y1 - y0, x1 - x0, &shift(outer), &shift(inner))?)
}

/// A ring mask (`outer` minus `inner` quadrilaterals) of an image's size.
pub(super) fn ring_mask(rows: i32, cols: i32, outer: &[(f32, f32); 4], inner: &[(f32, f32); 4]) -> Result<Mat, MatchError> {
    use opencv::core::{Point, Scalar};
    let mut m = Mat::zeros(rows, cols, opencv::core::CV_8UC1)?.to_mat()?;
    let poly = |q: &[(f32, f32); 4]| -> Vector<Point> { q.iter().map(|p| Point::new(p.0.round() as i32, p.1.round() as i32)).collect() };
    opencv::imgproc::fill_convex_poly(&mut m, &poly(outer), Scalar::all(255.0), opencv::imgproc::LINE_8, 0)?;
    opencv::imgproc::fill_convex_poly(&mut m, &poly(inner), Scalar::all(0.0), opencv::imgproc::LINE_8, 0)?;
    Ok(m)
}

/// Chromaticity (Lab a*, b*) histogram of the masked pixels, and how many.
pub(super) fn ab_histogram(bgr: &Mat, mask: &Mat) -> Result<(Mat, i32), MatchError> {
    let mut lab = Mat::default();
    opencv::imgproc::cvt_color_def(bgr, &mut lab, opencv::imgproc::COLOR_BGR2Lab)?;
    let images: Vector<Mat> = Vector::from_iter([lab]);
    let mut hist = Mat::default();
    let channels = Vector::<i32>::from_slice(&[1, 2]);
    let sizes = Vector::<i32>::from_slice(&[16, 16]);
    let ranges = Vector::<f32>::from_slice(&[0.0, 256.0, 0.0, 256.0]);
    opencv::imgproc::calc_hist(&images, &channels, mask, &mut hist, &sizes, &ranges, false)?;
    Ok((hist, opencv::core::count_non_zero(mask)?))
}

/// The surround check: the card's surroundings in the cutout against the
/// same surroundings in the robot image, placed by the card's homography.
/// Ok(distance) or Err(why it could not be checked).
pub fn surround_distance(cfg: &MatcherConfig, cutout: &Cutout, robot_bgr: &Mat, h: &[f64; 9]) -> Result<Result<f64, String>, MatchError> {
    let Some((inner, outer)) = cutout_ring(cfg, cutout) else {
        return Ok(Err("no card or no colour in the cutout".into()));
    };
    let Some(cut) = &cutout.colour else { return Ok(Err("no colour in the cutout".into())) };
    let (r_inner, r_outer) = match (place_quad(h, &inner), place_quad(h, &outer)) {
        (Ok(a), Ok(b)) => (a, b),
        (Err(e), _) | (_, Err(e)) => return Ok(Err(e)),
    };
    let (mut ch, cn) = ring_histogram(cut, &outer, &inner)?;
    let (mut rh, rn) = ring_histogram(robot_bgr, &r_outer, &r_inner)?;
    // Too few pixels to compare: the card is at an image edge, or the
    // homography squashed the ring.
    if cn < 100 || rn < 40 {
        return Ok(Err(format!("surround too small to compare ({cn} / {rn} px)")));
    }
    normalized(&mut ch)?;
    normalized(&mut rh)?;
    Ok(Ok(opencv::imgproc::compare_hist(&ch, &rh, opencv::imgproc::HISTCMP_BHATTACHARYYA)?))
}

/// The cutout's surround ring around its card (inner, outer quads, cutout
/// pixels); None without a card or colour.
pub(super) fn cutout_ring(cfg: &MatcherConfig, cutout: &Cutout) -> Option<([(f32, f32); 4], [(f32, f32); 4])> {
    let (Some(card), Some(_)) = (&cutout.card, &cutout.colour) else { return None };
    let quad = |grow: f32| -> [(f32, f32); 4] {
        let g = grow * card.width.max(card.height);
        let (x0, y0, x1, y1) = (card.x - g, card.y - g, card.x + card.width + g, card.y + card.height + g);
        [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
    };
    // The card's white border belongs to the card: the ring starts past it.
    Some((quad(0.1), quad(cfg.surround_ring)))
}

pub(super) fn normalized(hist: &mut Mat) -> Result<(), MatchError> {
    let src = hist.try_clone()?;
    Ok(opencv::core::normalize(&src, hist, 1.0, 0.0, opencv::core::NORM_L1, -1, &Mat::default())?)
}

/// How unlike box `twin` looks from box `chosen` in the robot's own image:
/// the Bhattacharyya distance of their Lab histograms (lightness coarse,
/// chromaticity fine) over each box's middle, the chosen box's card left
/// out. One camera, one light, one moment: only the objects differ, where
/// the cutout's ring against a robot box also differs by camera and by the
/// table behind. None where a box has too few pixels to compare.
pub(super) fn twin_unlikeness(robot_bgr: &Mat, dets: &Detections, chosen: usize, card: &card::Quad, twin: usize) -> Result<Option<f64>, MatchError> {
    let hist = |i: usize, leave_out: Option<&card::Quad>| -> Result<Option<Mat>, MatchError> {
        let Some(outer) = box_middle(&dets.boxes[i], robot_bgr, 0.2) else { return Ok(None) };
        // A quad of no area leaves the whole middle in.
        let inner = leave_out.copied().unwrap_or([outer[0]; 4]);
        let (mut h, n) = ring_histogram_by(robot_bgr, &outer, &inner, lab_histogram)?;
        if n < 40 {
            return Ok(None);
        }
        normalized(&mut h)?;
        Ok(Some(h))
    };
    Ok(match (hist(chosen, Some(card))?, hist(twin, None)?) {
        (Some(c), Some(t)) => Some(opencv::imgproc::compare_hist(&c, &t, opencv::imgproc::HISTCMP_BHATTACHARYYA)?),
        _ => None,
    })
}

/// A box's middle (`margin` of its width and height off each side) as a
/// quad clamped to the image, top-left first; None where under 4 px a side.
fn box_middle(b: &BoundingBox, img: &Mat, margin: f32) -> Option<card::Quad> {
    let (x0, y0) = ((b.x + margin * b.width).floor().max(0.0), (b.y + margin * b.height).floor().max(0.0));
    let (x1, y1) = ((b.x + (1.0 - margin) * b.width).ceil().min(img.cols() as f32), (b.y + (1.0 - margin) * b.height).ceil().min(img.rows() as f32));
    (x1 - x0 >= 4.0 && y1 - y0 >= 4.0).then_some([(x0, y0), (x1, y0), (x1, y1), (x0, y1)])
}

/// Lab histogram (L 4 bins, a* and b* 16 each) of the masked pixels, and
/// how many: a white mug and a grey one share their chromaticity.
fn lab_histogram(bgr: &Mat, mask: &Mat) -> Result<(Mat, i32), MatchError> {
    let mut lab = Mat::default();
    opencv::imgproc::cvt_color_def(bgr, &mut lab, opencv::imgproc::COLOR_BGR2Lab)?;
    let images: Vector<Mat> = Vector::from_iter([lab]);
    let mut hist = Mat::default();
    let channels = Vector::<i32>::from_slice(&[0, 1, 2]);
    let sizes = Vector::<i32>::from_slice(&[4, 16, 16]);
    let ranges = Vector::<f32>::from_slice(&[0.0, 256.0, 0.0, 256.0, 0.0, 256.0]);
    opencv::imgproc::calc_hist(&images, &channels, mask, &mut hist, &sizes, &ranges, false)?;
    Ok((hist, opencv::core::count_non_zero(mask)?))
}

/// How much farther box `twin` looks from the user's object than box
/// `chosen` does: the Bhattacharyya distance of each box's chromaticity
/// (its middle, where the object is; the chosen box's card left out) to
/// the cutout's surround ring, twin minus chosen. Both boxes are in the
/// same image, seen alike: only their objects differ. None where a side
/// has too few pixels to compare.
pub(super) fn twin_margin(cfg: &MatcherConfig, cutout: &Cutout, robot_bgr: &Mat, dets: &Detections, chosen: usize, card: &card::Quad, twin: usize) -> Result<Option<f64>, MatchError> {
    let (Some((inner, outer)), Some(cut)) = (cutout_ring(cfg, cutout), &cutout.colour) else { return Ok(None) };
    let (mut ring, n) = ring_histogram(cut, &outer, &inner)?;
    if n < 100 {
        return Ok(None);
    }
    normalized(&mut ring)?;
    let box_distance = |i: usize, leave_out: Option<&card::Quad>| -> Result<Option<f64>, MatchError> {
        // The middle 70 % of the box: less of the table behind the object.
        let Some(outer) = box_middle(&dets.boxes[i], robot_bgr, 0.15) else { return Ok(None) };
        // A quad of no area leaves the whole region in.
        let inner = leave_out.copied().unwrap_or([outer[0]; 4]);
        let (mut h, n) = ring_histogram(robot_bgr, &outer, &inner)?;
        if n < 40 {
            return Ok(None);
        }
        normalized(&mut h)?;
        Ok(Some(opencv::imgproc::compare_hist(&ring, &h, opencv::imgproc::HISTCMP_BHATTACHARYYA)?))
    };
    Ok(match (box_distance(chosen, Some(card))?, box_distance(twin, None)?) {
        (Some(c), Some(t)) => Some(t - c),
        _ => None,
    })
}

/// A RANSAC similarity (rotation, uniform scale, shift) of matched pairs as
/// a 3×3 matrix: it cannot mirror or fold, where a homography fitted on a
/// few clustered inliers can.
pub(super) fn similarity(src: &[(f32, f32)], dst: &[(f32, f32)], ransac_px: f64) -> Result<Option<[f64; 9]>, MatchError> {
    if src.len() < 3 {
        return Ok(None);
    }
    let s: Vector<Point2f> = src.iter().map(|p| Point2f::new(p.0, p.1)).collect();
    let d: Vector<Point2f> = dst.iter().map(|p| Point2f::new(p.0, p.1)).collect();
    let mut mask = Mat::default();
    let m = opencv::calib3d::estimate_affine_partial_2d(&s, &d, &mut mask, opencv::calib3d::RANSAC, ransac_px, 2000, 0.99, 10)?;
    if m.empty() {
        return Ok(None);
    }
    let at = |r: i32, c: i32| m.at_2d::<f64>(r, c).copied();
    Ok(Some([at(0, 0)?, at(0, 1)?, at(0, 2)?, at(1, 0)?, at(1, 1)?, at(1, 2)?, 0.0, 0.0, 1.0]))
}

/// Whether a verified box's card is the cutout's: its surround looks alike
/// and it shows the same pictogram (always true with the surround check off
/// or without a card, e.g. a secondary object). The card is placed by the
/// box's homography; where that cannot place it (folded, squashed), by a
/// similarity of the same matched pairs.
pub fn surround_ok(cfg: &MatcherConfig, cutout: &Cutout, robot: &RobotView, h: Option<&[f64; 9]>, src: &[(f32, f32)], dst: &[(f32, f32)]) -> Result<Result<(), String>, MatchError> {
    if !checks_surround(cfg, cutout) {
        return Ok(Ok(()));
    }
    let (Some(bgr), Some(h)) = (robot.colour, h) else {
        return Ok(Err("surround check needs the robot's colour image and a homography".into()));
    };
    let mut placed = *h;
    let mut measured = surround_distance(cfg, cutout, bgr, h)?;
    if let Err(by_homography) = &measured
        && let Some(sim) = similarity(src, dst, cfg.ransac_px)?
    {
        measured = surround_distance(cfg, cutout, bgr, &sim)?.map_err(|e| format!("{by_homography}; by a similarity: {e}"));
        placed = sim;
    }
    match measured {
        Ok(d) if d <= cfg.surround_max_distance => {}
        Ok(d) => return Ok(Err(format!("the card's surround differs (distance {d:.2}, max {:.2})", cfg.surround_max_distance))),
        Err(e) => return Ok(Err(format!("surround not checked: {e}"))),
    }
    if cfg.icon_min_correlation <= 0.0 {
        return Ok(Ok(()));
    }
    match icon_correlation(cutout, &robot.gray, &placed)? {
        Ok(c) if c >= cfg.icon_min_correlation => {}
        Ok(c) => return Ok(Err(format!("the card shows another pictogram (correlation {c:.2}, min {:.2})", cfg.icon_min_correlation))),
        Err(e) => return Ok(Err(format!("pictogram not compared: {e}"))),
    }
    Ok(match super::witness::other_card_where_placed(cfg, cutout, robot, &placed)? {
        Some(why) => Err(why),
        None => Ok(()),
    })
}

/// Side of the square both pictograms are compared at: their shapes, not
/// their pixels (the robot sees the card far smaller and blurrier).
pub(super) const ICON_SIDE: i32 = 8;

/// Normalized cross-correlation of the pictogram inside the cutout's card
/// (past its frame, which every card shares) with the robot's pixels where
/// `h` (cutout → robot) puts it.
pub fn icon_correlation(cutout: &Cutout, robot_gray: &Mat, h: &[f64; 9]) -> Result<Result<f64, String>, MatchError> {
    use opencv::core::{BORDER_CONSTANT, Scalar, Size};
    use opencv::imgproc::{INTER_AREA, INTER_LINEAR, WARP_INVERSE_MAP};
    let (Some(card), Some(cut)) = (&cutout.card, &cutout.colour) else {
        return Ok(Err("no card or no colour in the cutout".into()));
    };
    // The card's inside: its frame (stroke at 5–12 % of the side) left out.
    let m = 0.15;
    let (x0, y0, w, hh) = (card.x + m * card.width, card.y + m * card.height, card.width * (1.0 - 2.0 * m), card.height * (1.0 - 2.0 * m));
    if w < 4.0 || hh < 4.0 {
        return Ok(Err(format!("the card is {:.0}×{:.0} px", card.width, card.height)));
    }
    let big = 4 * ICON_SIDE;
    // Square (0..big)² → cutout → robot: warp the robot image into the
    // square. The square is the card's inside: on its quad where the frame
    // was found, else inside its box.
    let s = match cutout.card_quad.as_ref().and_then(|q| card::perspective(&card::UNIT, q)) {
        Some(on_card) => {
            let k = (1.0 - 2.0 * m) as f64 / big as f64;
            compose(&on_card, &[k, 0.0, m as f64, 0.0, k, m as f64, 0.0, 0.0, 1.0])
        }
        None => {
            let (sx, sy) = (w as f64 / big as f64, hh as f64 / big as f64);
            [sx, 0.0, x0 as f64, 0.0, sy, y0 as f64, 0.0, 0.0, 1.0]
        }
    };
    let hs = compose(h, &s);
    let hm = Mat::from_slice_2d(&[&hs[0..3], &hs[3..6], &hs[6..9]])?;
    let (mut robot_sq, mut cut_gray, mut cut_sq) = (Mat::default(), Mat::default(), Mat::default());
    opencv::imgproc::warp_perspective(robot_gray, &mut robot_sq, &hm, Size::new(big, big), INTER_LINEAR | WARP_INVERSE_MAP, BORDER_CONSTANT, Scalar::all(0.0))?;
    opencv::imgproc::cvt_color_def(cut, &mut cut_gray, opencv::imgproc::COLOR_BGR2GRAY)?;
    let sm = Mat::from_slice_2d(&[&s[0..3], &s[3..6], &s[6..9]])?;
    opencv::imgproc::warp_perspective(&cut_gray, &mut cut_sq, &sm, Size::new(big, big), INTER_LINEAR | WARP_INVERSE_MAP, BORDER_CONSTANT, Scalar::all(0.0))?;
    let small = |m: &Mat| -> Result<Vec<f64>, MatchError> {
        let mut out = Mat::default();
        opencv::imgproc::resize(m, &mut out, Size::new(ICON_SIDE, ICON_SIDE), 0.0, 0.0, INTER_AREA)?;
        Ok(out.data_bytes()?.iter().map(|&v| v as f64).collect())
    };
    let (a, b) = (small(&cut_sq)?, small(&robot_sq)?);
    let all: Vec<usize> = (0..a.len()).collect();
    // A flat square: nothing to compare (the card washed out, or off the image).
    Ok(super::texture::correlation(&a, &b, &all, 25.0).ok_or_else(|| "no pictogram to compare (a flat card)".into()))
}

/// `a` after `b` (3×3, row-major).
pub(super) fn compose(a: &[f64; 9], b: &[f64; 9]) -> [f64; 9] {
    let mut out = [0.0; 9];
    for r in 0..3 {
        for c in 0..3 {
            out[r * 3 + c] = (0..3).map(|k| a[r * 3 + k] * b[k * 3 + c]).sum();
        }
    }
    out
}
