//! Geometric verification: pairs of matched keypoints, RANSAC homography
//! or fundamental-matrix inliers, the inliers off the card.

use opencv::core::{DMatch, Mat, Point2f, Vector};
use opencv::prelude::*;

use super::*;

/// RANSAC fundamental-matrix inliers of matched pairs (None under 8 pairs).
pub fn fundamental_inliers(src: &[(f32, f32)], dst: &[(f32, f32)], ransac_px: f64) -> Result<Option<Vec<bool>>, MatchError> {
    if src.len() < 8 {
        return Ok(None);
    }
    let s: Vector<Point2f> = src.iter().map(|p| Point2f::new(p.0, p.1)).collect();
    let d: Vector<Point2f> = dst.iter().map(|p| Point2f::new(p.0, p.1)).collect();
    let mut mask = Mat::default();
    let f = opencv::calib3d::find_fundamental_mat(&s, &d, opencv::calib3d::FM_RANSAC, ransac_px, 0.99, 1000, &mut mask)?;
    if f.empty() {
        return Ok(None);
    }
    Ok(Some(mask.data_bytes()?.iter().map(|&b| b != 0).collect()))
}

/// Verified matches of a candidate: all inliers, inliers on the object
/// (off the cutout's card, and, with `robot_card_margin` on, off every
/// card the robot sees), and the homography (cutout → robot pixels) where
/// one was fitted.
///
/// A card's frame and print are no object's own: with the card looked at
/// hidden from the robot, matches from the cutout's object onto the frame
/// of a card alike on the object beside "confirm" that object (a tea box
/// looked at, the bottle beside it sent).
pub(super) fn verify(cfg: &MatcherConfig, cutout: &Cutout, robot: &RobotView, src: &[(f32, f32)], dst: &[(f32, f32)]) -> Result<(usize, usize, Option<[f64; 9]>), MatchError> {
    let (mask, h) = match cfg.verification {
        Verification::None => return Ok((0, 0, None)),
        Verification::Homography => match homography(src, dst, cfg.ransac_px)? {
            Some((h, m)) => (Some(m), Some(h)),
            None => (None, None),
        },
        Verification::Fundamental => (fundamental_inliers(src, dst, cfg.ransac_px)?, None),
    };
    let Some(mask) = mask else { return Ok((0, 0, None)) };
    let all = mask.iter().filter(|&&b| b).count();
    // The robot points of the inliers off the cutout's card.
    let mut off_card = mask.iter().zip(src.iter().zip(dst)).filter(|(b, (p, _))| **b && !cutout.on_card(p.0, p.1)).map(|(_, (_, q))| *q).peekable();
    let on_object = if cfg.robot_card_margin < 0.0 || off_card.peek().is_none() {
        off_card.count()
    } else {
        let cards = robot.all_cards()?;
        off_card.filter(|q| !cards.iter().any(|c| near_card(c, *q, cfg.robot_card_margin as f32))).count()
    };
    Ok((all, on_object, h))
}

/// Whether `p` lies on card `q`: its bounds grown by `margin` of its
/// larger side.
fn near_card(q: &card::Quad, p: (f32, f32), margin: f32) -> bool {
    let (x0, y0, x1, y1) = card::bounds(q);
    let m = margin * (x1 - x0).max(y1 - y0);
    p.0 >= x0 - m && p.0 < x1 + m && p.1 >= y0 - m && p.1 < y1 + m
}

/// RANSAC homography of matched point pairs: the 3×3 matrix (row-major)
/// and which pairs are inliers; None with fewer than 4 pairs or no model.
pub fn homography(src: &[(f32, f32)], dst: &[(f32, f32)], ransac_px: f64) -> Result<Option<([f64; 9], Vec<bool>)>, MatchError> {
    if src.len() < 4 {
        return Ok(None);
    }
    let s: Vector<Point2f> = src.iter().map(|p| Point2f::new(p.0, p.1)).collect();
    let d: Vector<Point2f> = dst.iter().map(|p| Point2f::new(p.0, p.1)).collect();
    let mut mask = Mat::default();
    let h = opencv::calib3d::find_homography(&s, &d, &mut mask, opencv::calib3d::RANSAC, ransac_px)?;
    if h.empty() {
        return Ok(None);
    }
    let mut m = [0.0; 9];
    for (i, v) in m.iter_mut().enumerate() {
        *v = *h.at_2d::<f64>(i as i32 / 3, i as i32 % 3)?;
    }
    let inliers = mask.data_bytes()?.iter().map(|&b| b != 0).collect();
    Ok(Some((m, inliers)))
}

/// How many matched pairs a RANSAC homography explains (0 with fewer than 4).
pub fn homography_inliers(src: &[(f32, f32)], dst: &[(f32, f32)], ransac_px: f64) -> Result<usize, MatchError> {
    Ok(homography(src, dst, ransac_px)?.map_or(0, |(_, m)| m.iter().filter(|&&b| b).count()))
}

pub(super) fn pairs(q: &Features, t: &Features, ms: &[DMatch], dx: f32, dy: f32) -> Result<(Vec<(f32, f32)>, Vec<(f32, f32)>), MatchError> {
    let mut a = Vec::with_capacity(ms.len());
    let mut b = Vec::with_capacity(ms.len());
    for m in ms {
        a.push(q.point(m.query_idx as usize)?);
        let p = t.point(m.train_idx as usize)?;
        b.push((p.0 + dx, p.1 + dy));
    }
    Ok((a, b))
}
