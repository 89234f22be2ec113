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
pub mod features;
mod framed;
pub mod service;
mod surround;

use std::cell::RefCell;
use std::collections::HashMap;
use std::rc::Rc;

use linfa::traits::{Fit, Predict};
use ndarray::Array2;
use opencv::core::{DMatch, Mat, Point2f, Rect, Vector};
use opencv::prelude::*;

use crate::schema::{BoundingBox, Detections, Image, MatchMethod, encoding};
use features::{Features, cv, detect, ratio_matches};

pub use config::{MatcherConfig, Verification};
use framed::*;
use surround::*;
pub use surround::{icon_correlation, surround_distance, surround_ok};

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
}

impl Decision {
    fn reject(reason: String, method: Option<MatchMethod>) -> Self {
        Self { object: Err(reason), method, good_matches: 0, inliers: 0, score: 0.0, card: None }
    }
}

/// An 8-bit gray copy of an image (bgr8, rgb8, mono8).
pub fn gray(image: &Image) -> Result<Mat, String> {
    let m = crate::cvmat::image_view(image)?;
    let mut out = Mat::default();
    match image.encoding.as_str() {
        encoding::BGR8 => cv(opencv::imgproc::cvt_color_def(&m, &mut out, opencv::imgproc::COLOR_BGR2GRAY))?,
        encoding::RGB8 => cv(opencv::imgproc::cvt_color_def(&m, &mut out, opencv::imgproc::COLOR_RGB2GRAY))?,
        encoding::MONO8 => out = cv(m.try_clone())?,
        other => return Err(format!("cannot match on a {other} image")),
    }
    Ok(out)
}

/// A bgr8 copy of a colour image (bgr8, rgb8); None for mono8.
pub fn bgr(image: &Image) -> Result<Option<Mat>, String> {
    let m = crate::cvmat::image_view(image)?;
    let mut out = Mat::default();
    match image.encoding.as_str() {
        encoding::BGR8 => out = cv(m.try_clone())?,
        encoding::RGB8 => cv(opencv::imgproc::cvt_color_def(&m, &mut out, opencv::imgproc::COLOR_RGB2BGR))?,
        encoding::MONO8 => return Ok(None),
        other => return Err(format!("cannot match on a {other} image")),
    }
    Ok(Some(out))
}

/// The part of `img` inside `b`, clamped; None when too small.
fn crop(img: &Mat, b: &BoundingBox, min_px: f32) -> Result<Option<(Mat, f32, f32)>, String> {
    let (w, h) = (img.cols() as f32, img.rows() as f32);
    let x0 = b.x.max(0.0).floor();
    let y0 = b.y.max(0.0).floor();
    let x1 = (b.x + b.width).min(w).ceil();
    let y1 = (b.y + b.height).min(h).ceil();
    if !(x1 - x0 >= min_px && y1 - y0 >= min_px) {
        return Ok(None);
    }
    let roi = cv(Mat::roi(img, Rect::new(x0 as i32, y0 as i32, (x1 - x0) as i32, (y1 - y0) as i32)))?;
    Ok(Some((cv(roi.try_clone())?, x0, y0)))
}

/// The cutout's features and where its pictogram card is (cutout pixels).
pub struct Cutout {
    pub features: Features,
    pub card: Option<BoundingBox>,
    /// The cutout in colour (bgr8), for the surround check.
    pub colour: Option<Mat>,
    /// The card's own corners in the cutout, where its frame was found
    /// (card::find_cards): the box above is only the card's bounds.
    pub card_quad: Option<card::Quad>,
}

impl Cutout {
    /// The cutout's colour, for the surround check.
    pub fn with_colour(self, bgr: Mat) -> Self {
        Self { colour: Some(bgr), ..self }
    }
    pub fn len(&self) -> usize {
        self.features.len()
    }
    pub fn is_empty(&self) -> bool {
        self.features.is_empty()
    }
    /// On the card, with a margin for the descriptor's support.
    fn on_card(&self, x: f32, y: f32) -> bool {
        self.card.as_ref().is_some_and(|p| {
            let m = 0.15 * p.width.max(p.height);
            x >= p.x - m && x < p.x + p.width + m && y >= p.y - m && y < p.y + p.height + m
        })
    }
}

/// Features of the cutout; the pictogram's keypoints are dropped when the
/// configuration masks it (`pictogram` in cutout pixels).
pub fn cutout_features(cfg: &MatcherConfig, cutout: &Mat, pictogram: Option<&BoundingBox>) -> Result<Cutout, String> {
    Cutout::card_of(cutout, pictogram)?.with_features(cfg, detect_cutout(cfg, cutout)?)
}

/// The cutout's keypoints and descriptors (gray, in its own pixels), at
/// most `cutout_short_px` short side.
fn detect_cutout(cfg: &MatcherConfig, gray: &Mat) -> Result<Features, String> {
    let short = gray.cols().min(gray.rows()) as f32;
    if cfg.cutout_short_px <= 0.0 || short <= cfg.cutout_short_px {
        return detect(cfg.detector, gray);
    }
    let k = cfg.cutout_short_px / short;
    let mut small = Mat::default();
    cv(opencv::imgproc::resize(gray, &mut small, opencv::core::Size::new(0, 0), k as f64, k as f64, opencv::imgproc::INTER_AREA))?;
    scale_keypoints(detect(cfg.detector, &small)?, 1.0 / k)
}

impl Cutout {
    /// The cutout before its features: where its card is.
    fn card_of(cutout: &Mat, pictogram: Option<&BoundingBox>) -> Result<Self, String> {
        let card_quad = match pictogram {
            Some(p) => card_in_cutout(cutout, p)?,
            None => None,
        };
        Ok(Cutout { features: Features::empty(), card: pictogram.cloned(), colour: None, card_quad })
    }

    /// With its features `f`, less the card's where the configuration
    /// masks it.
    fn with_features(self, cfg: &MatcherConfig, f: Features) -> Result<Self, String> {
        let c = Cutout { features: f, ..self };
        if !cfg.mask_pictogram || c.card.is_none() {
            return Ok(c);
        }
        let mut kept = Features::empty();
        for i in 0..c.features.len() {
            let (x, y) = c.features.point(i)?;
            if c.on_card(x, y) {
                continue;
            }
            kept.keypoints.push(cv(c.features.keypoints.get(i))?);
            cv(kept.descriptors.push_back(&cv(c.features.descriptors.row(i as i32))?))?;
        }
        Ok(Cutout { features: kept, ..c })
    }
}

/// The card found by its frame inside the pictogram's box (grown a little:
/// the box may be tight), the one covering most of the box; None where no
/// frame is found or none covers half the box.
pub fn card_in_cutout(cutout: &Mat, p: &BoundingBox) -> Result<Option<card::Quad>, String> {
    let area = card::signed_area;
    let box_area = p.width * p.height;
    Ok(card::find_cards(cutout, grown(p, 0.15))?
        .into_iter()
        .filter(|q| {
            let a = area(q);
            a >= 0.5 * box_area && a <= 1.5 * box_area
        })
        .max_by(|a, b| area(a).total_cmp(&area(b))))
}

/// The cutout of a selection: features of its gray copy, and its colour
/// where it has one (the surround check needs it).
pub fn cutout_of_image(cfg: &MatcherConfig, image: &Image, pictogram: Option<&BoundingBox>) -> Result<Cutout, String> {
    let c = cutout_features(cfg, &gray(image)?, pictogram)?;
    Ok(match bgr(image)? {
        Some(colour) => c.with_colour(colour),
        None => c,
    })
}

/// RANSAC fundamental-matrix inliers of matched pairs (None under 8 pairs).
pub fn fundamental_inliers(src: &[(f32, f32)], dst: &[(f32, f32)], ransac_px: f64) -> Result<Option<Vec<bool>>, String> {
    if src.len() < 8 {
        return Ok(None);
    }
    let s: Vector<Point2f> = src.iter().map(|p| Point2f::new(p.0, p.1)).collect();
    let d: Vector<Point2f> = dst.iter().map(|p| Point2f::new(p.0, p.1)).collect();
    let mut mask = Mat::default();
    let f = cv(opencv::calib3d::find_fundamental_mat(&s, &d, opencv::calib3d::FM_RANSAC, ransac_px, 0.99, 1000, &mut mask))?;
    if f.empty() {
        return Ok(None);
    }
    Ok(Some(cv(mask.data_bytes())?.iter().map(|&b| b != 0).collect()))
}

/// Verified matches of a candidate: all inliers, inliers off the card, and
/// the homography (cutout → robot pixels) where one was fitted.
fn verify(cfg: &MatcherConfig, cutout: &Cutout, src: &[(f32, f32)], dst: &[(f32, f32)]) -> Result<(usize, usize, Option<[f64; 9]>), String> {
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
    let off_card = mask.iter().zip(src).filter(|(b, p)| **b && !cutout.on_card(p.0, p.1)).count();
    Ok((all, off_card, h))
}

/// The robot image as the matcher needs it: gray for features, colour (when
/// given a bgr8 image) for the surround check; and what one decision would
/// otherwise compute twice (the card rule is tried in comparative, then in
/// the wild; the cutout's features are detected beside it). A view serves
/// one cutout: its framed cards were turned and compared to that cutout's.
pub struct RobotView<'a> {
    gray: std::borrow::Cow<'a, Mat>,
    colour: Option<&'a Mat>,
    /// Each box's framed cards, by box index.
    framed: RefCell<HashMap<usize, Vec<FramedCard>>>,
    /// Every card found by its frame anywhere in the image, once a
    /// decision needs them (the rivals of a card that decides).
    all_cards: RefCell<Option<Rc<Vec<card::Quad>>>>,
    /// Features of robot crops, by region (its bits).
    crops: RefCell<HashMap<[u32; 4], Rc<Option<(Features, f32, f32)>>>>,
}

impl<'a> RobotView<'a> {
    pub fn of(robot: &'a Mat) -> Result<Self, String> {
        let (gray, colour) = if robot.channels() != 3 {
            (std::borrow::Cow::Borrowed(robot), None)
        } else {
            let mut g = Mat::default();
            cv(opencv::imgproc::cvt_color_def(robot, &mut g, opencv::imgproc::COLOR_BGR2GRAY))?;
            (std::borrow::Cow::Owned(g), Some(robot))
        };
        Ok(Self { gray, colour, framed: RefCell::default(), all_cards: RefCell::default(), crops: RefCell::default() })
    }

    /// The cards of the whole image, found tile by tile (a card's frame is
    /// too thin to find at the native scale of the whole image), each once.
    fn all_cards(&self) -> Result<Rc<Vec<card::Quad>>, String> {
        if let Some(c) = self.all_cards.borrow().as_ref() {
            return Ok(c.clone());
        }
        let (w, h) = (self.gray.cols(), self.gray.rows());
        let starts = |len: i32| {
            let mut v: Vec<i32> = (0..).map(|k| k * RIVAL_TILE_STRIDE).take_while(|&x| x + RIVAL_TILE < len).collect();
            v.push((len - RIVAL_TILE).max(0));
            v
        };
        let mut found: Vec<card::Quad> = Vec::new();
        for y in starts(h) {
            for x in starts(w) {
                for q in card::find_cards(&self.gray, Rect::new(x, y, RIVAL_TILE, RIVAL_TILE))? {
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
        }
        let found = Rc::new(found);
        *self.all_cards.borrow_mut() = Some(found.clone());
        Ok(found)
    }

    /// `crop_features` of region `b`, once per region.
    fn crop(&self, cfg: &MatcherConfig, b: &BoundingBox) -> Result<Rc<Option<(Features, f32, f32)>>, String> {
        let key = [b.x, b.y, b.width, b.height].map(f32::to_bits);
        if let Some(f) = self.crops.borrow().get(&key) {
            return Ok(f.clone());
        }
        let f = Rc::new(crop_features(cfg, &self.gray, b)?);
        self.crops.borrow_mut().insert(key, f.clone());
        Ok(f)
    }
}

/// Keypoints found on a scaled image, back in the original's pixels.
fn scale_keypoints(f: Features, k: f32) -> Result<Features, String> {
    let mut kps = Vector::new();
    for kp in f.keypoints.iter() {
        let mut kp = kp;
        kp.set_pt(Point2f::new(kp.pt().x * k, kp.pt().y * k));
        kp.set_size(kp.size() * k);
        kps.push(kp);
    }
    Ok(Features { keypoints: kps, descriptors: f.descriptors })
}

/// RANSAC homography of matched point pairs: the 3×3 matrix (row-major)
/// and which pairs are inliers; None with fewer than 4 pairs or no model.
pub fn homography(src: &[(f32, f32)], dst: &[(f32, f32)], ransac_px: f64) -> Result<Option<([f64; 9], Vec<bool>)>, String> {
    if src.len() < 4 {
        return Ok(None);
    }
    let s: Vector<Point2f> = src.iter().map(|p| Point2f::new(p.0, p.1)).collect();
    let d: Vector<Point2f> = dst.iter().map(|p| Point2f::new(p.0, p.1)).collect();
    let mut mask = Mat::default();
    let h = cv(opencv::calib3d::find_homography(&s, &d, &mut mask, opencv::calib3d::RANSAC, ransac_px))?;
    if h.empty() {
        return Ok(None);
    }
    let mut m = [0.0; 9];
    for (i, v) in m.iter_mut().enumerate() {
        *v = *cv(h.at_2d::<f64>(i as i32 / 3, i as i32 % 3))?;
    }
    let inliers = cv(mask.data_bytes())?.iter().map(|&b| b != 0).collect();
    Ok(Some((m, inliers)))
}

/// How many matched pairs a RANSAC homography explains (0 with fewer than 4).
pub fn homography_inliers(src: &[(f32, f32)], dst: &[(f32, f32)], ransac_px: f64) -> Result<usize, String> {
    Ok(homography(src, dst, ransac_px)?.map_or(0, |(_, m)| m.iter().filter(|&&b| b).count()))
}

fn pairs(q: &Features, t: &Features, ms: &[DMatch], dx: f32, dy: f32) -> Result<(Vec<(f32, f32)>, Vec<(f32, f32)>), String> {
    let mut a = Vec::with_capacity(ms.len());
    let mut b = Vec::with_capacity(ms.len());
    for m in ms {
        a.push(q.point(m.query_idx as usize)?);
        let p = t.point(m.train_idx as usize)?;
        b.push((p.0 + dx, p.1 + dy));
    }
    Ok((a, b))
}

/// Finds the selected object among the robot's detections. `robot`: the
/// robot image, 8-bit gray, or bgr8 (needed for the surround check).
/// `allowed`: class names the task accepts; `exclude`: a box already taken
/// (the primary object, when matching the secondary).
pub fn find_object(cfg: &MatcherConfig, cutout: &Cutout, allowed: &[String], robot: &Mat, dets: &Detections, exclude: Option<usize>) -> Result<Decision, String> {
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
) -> Result<Decision, String> {
    let cut_gray = gray(cutout)?;
    let of_cutout = || {
        let c = Cutout::card_of(&cut_gray, pictogram)?;
        Ok::<_, String>(match bgr(cutout)? {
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
            Ok::<_, String>((c, view))
        })();
        let features = job.join().map_err(|_| "the cutout's feature detection panicked".to_string());
        let (c, view) = ahead?;
        decide(cfg, &c.with_features(cfg, features??)?, allowed, &view, dets, exclude)
    })
}

/// The features of a selection's cutout, described before the selection
/// comes (the gaze cursor sends the cutout while its dwell still runs), for
/// `find_object_in_image`.
pub fn describe_cutout(cfg: &MatcherConfig, cutout: &Image) -> Result<Features, String> {
    detect_cutout(cfg, &gray(cutout)?)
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
/// (then, in the wild, on all) and the crop its box is matched on.
fn card_side(cfg: &MatcherConfig, cutout: &Cutout, robot: &RobotView, dets: &Detections, allowed: &[String], exclude: Option<usize>) -> Result<(), String> {
    let mut sets = vec![candidates(dets, allowed, exclude)];
    if cfg.in_the_wild {
        sets.push(all_boxes(dets, exclude));
    }
    for of in sets.iter().filter(|of| !of.is_empty()) {
        if let Some(Decision { object: Ok(i), card, .. }) = by_card(cfg, cutout, robot, dets, of, None)? {
            robot.crop(cfg, &card_region(&dets.boxes[i], card.as_ref()))?;
            return Ok(());
        }
    }
    Ok(())
}

fn decide(cfg: &MatcherConfig, cutout: &Cutout, allowed: &[String], robot: &RobotView, dets: &Detections, exclude: Option<usize>) -> Result<Decision, String> {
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

/// Features of a robot box's crop (clamped to the image; scaled up first
/// when small), in crop pixels, and the crop's origin; None when the box is
/// too small to match.
pub fn crop_features(cfg: &MatcherConfig, gray: &Mat, b: &BoundingBox) -> Result<Option<(Features, f32, f32)>, String> {
    let Some((img, x0, y0)) = crop(gray, b, cfg.min_box_px)? else { return Ok(None) };
    let short = img.cols().min(img.rows()) as f32;
    let k = if short < cfg.upscale_to_px { cfg.upscale_to_px / short } else { 1.0 };
    let f = if k > 1.0 {
        let mut big = Mat::default();
        cv(opencv::imgproc::resize(&img, &mut big, opencv::core::Size::new(0, 0), k as f64, k as f64, opencv::imgproc::INTER_LINEAR))?;
        scale_keypoints(detect(cfg.detector, &big)?, 1.0 / k)?
    } else {
        detect(cfg.detector, &img)?
    };
    Ok(Some((f, x0, y0)))
}

/// Features of the whole robot image, for the in-the-wild fallback.
pub fn frame_features(cfg: &MatcherConfig, gray: &Mat) -> Result<Features, String> {
    detect(cfg.detector, gray)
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
fn matches_on(cfg: &MatcherConfig, cutout: &Cutout, robot: &RobotView, dets: &Detections, i: usize) -> Result<Option<OnBox>, String> {
    let crop = robot.crop(cfg, &dets.boxes[i])?;
    let Some((f, x0, y0)) = crop.as_ref() else { return Ok(None) };
    let good = ratio_matches(cfg.matcher, cfg.detector, &cutout.features, f, cfg.ratio)?;
    let (a, b) = pairs(&cutout.features, f, &good, *x0, *y0)?;
    let (inliers, on_object, h) = verify(cfg, cutout, &a, &b)?;
    Ok(Some(OnBox { good: good.len(), pairs: (a, b), inliers, on_object, h }))
}

fn comparative(cfg: &MatcherConfig, cutout: &Cutout, robot: &RobotView, dets: &Detections, candidates: &[usize]) -> Result<Decision, String> {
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
        surround_ok(cfg, cutout, robot, h.as_ref(), &pairs.0, &pairs.1)?.and_then(|()| card_owned_by(cutout, h.as_ref(), dets, i)).map(|()| i)
    } else {
        Err(format!("best box has {good} matches, {inliers} inliers, {on_object} off the pictogram (need {}, {}, {})", cfg.min_matches, min_inliers(cfg, cutout), cfg.min_object_inliers))
    };
    // The card for the localizer only where the homography places it: a
    // similarity is close enough to compare the surround's colours, not to
    // cut the card's depth points out (it was ~12 px off on SU1's cup).
    let card = object.as_ref().ok().and_then(|_| card_in_robot(cutout, h.as_ref()));
    Ok(Decision { object, method, good_matches: good as u32, inliers: inliers as u32, score: s, card })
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
    let q = q.map(|p| (p[0], p[1]));
    let overlaps: Vec<f32> = dets.boxes.iter().map(|b| overlap(&q, b)).collect();
    match (0..overlaps.len()).filter(|&j| overlaps[j] > 0.0).max_by(|&a, &b| overlaps[a].total_cmp(&overlaps[b]).then(b.cmp(&a))) {
        Some(owner) if owner == i => Ok(()),
        Some(owner) => Err(format!("the matches are on box {i} but place the card on box {owner}")),
        None => Err(format!("the matches are on box {i} but place the card on no box")),
    }
}

/// A card decision held to the paper's rule: ≥ `card_min_matches` ratio-test
/// matches between the cutout and the chosen box, grown to hold its card
/// (the cutout holds the card and its object; a fork's card stands half
/// out of the fork's box). And the cutout's matches must not point to
/// another box of `of` whose card the frame finder missed
/// ([`card_placed_elsewhere`]).
fn with_matches(cfg: &MatcherConfig, cutout: &Cutout, robot: &RobotView, dets: &Detections, d: Decision, of: &[usize]) -> Result<Decision, String> {
    let Ok(i) = d.object else { return Ok(d) };
    let good = match robot.crop(cfg, &card_region(&dets.boxes[i], d.card.as_ref()))?.as_ref() {
        Some((f, _, _)) => ratio_matches(cfg.matcher, cfg.detector, &cutout.features, f, cfg.ratio)?.len(),
        None => 0,
    };
    if good < cfg.card_min_matches {
        return Ok(Decision { object: Err(format!("the card found by its frame is on a box with {good} matches (need {})", cfg.card_min_matches)), good_matches: good as u32, card: None, ..d });
    }
    if let Some(why) = card_placed_elsewhere(cfg, cutout, robot, dets, i, of)? {
        return Ok(Decision { object: Err(format!("the card found by its frame is on box {i}, but {why}")), good_matches: good as u32, card: None, ..d });
    }
    Ok(Decision { good_matches: good as u32, ..d })
}

/// A box of `of` other than `chosen`, with no card found by its frame,
/// where the cutout's matches say the card looked at may be: the frame
/// finder missed a card there (a fork's, low at its foot), and the one
/// looked at may be that one. Why, where one is.
///
/// Either the matches verify there (≥ `min_inliers`) and place a card
/// showing the cutout's pictogram; or they verify there at all (≥
/// `surround_min_inliers`) while on the chosen box none lies off its card
/// (< `min_object_inliers`): the card matches, its object does not.
fn card_placed_elsewhere(cfg: &MatcherConfig, cutout: &Cutout, robot: &RobotView, dets: &Detections, chosen: usize, of: &[usize]) -> Result<Option<String>, String> {
    if cutout.card.is_none() || cfg.verification == Verification::None {
        return Ok(None);
    }
    let mut chosen_on_object = None;
    for &j in of.iter().filter(|&&j| j != chosen) {
        if !framed_cards(cfg, cutout, robot, dets, &[j])?.is_empty() {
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

/// A card decision for a box whose class the task does not take, held to
/// the comparative rule: the cutout's features verified on that box, off
/// the card too. The same card sits on several objects; the one the robot
/// sees may be on another object than the one looked at (a box the task
/// takes, refused), and only the object's own features tell.
pub fn object_confirms(cfg: &MatcherConfig, cutout: &Cutout, robot: &RobotView, dets: &Detections, i: usize, d: Decision) -> Result<Decision, String> {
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

fn in_the_wild(cfg: &MatcherConfig, cutout: &Cutout, allowed: &[String], robot: &RobotView, dets: &Detections, exclude: Option<usize>) -> Result<Decision, String> {
    let method = Some(MatchMethod::InTheWild);
    // Any box may carry the card: the detector may have named its object
    // wrongly (the reason for going in the wild).
    if let Some(d) = by_card(cfg, cutout, robot, dets, &all_boxes(dets, exclude), method)? {
        let d = with_matches(cfg, cutout, robot, dets, d, &all_boxes(dets, exclude))?;
        // Where boxes the task takes are in view (and comparative refused
        // them), the card on a box it does not take may be the same card on
        // another object than the one looked at: its object must agree too.
        let takes_one_in_view = !candidates(dets, allowed, exclude).is_empty();
        return match d.object {
            Ok(i) if takes_one_in_view && !allowed.contains(&dets.boxes[i].label) => object_confirms(cfg, cutout, robot, dets, i, d),
            _ => Ok(d),
        };
    }
    let f = frame_features(cfg, &robot.gray)?;
    let good = ratio_matches(cfg.matcher, cfg.detector, &cutout.features, &f, cfg.ratio)?;
    if good.is_empty() || good.len() < cfg.wild_min_matches {
        return Ok(Decision { good_matches: good.len() as u32, ..Decision::reject(format!("{} matches in the whole image", good.len()), method) });
    }
    let (src, dst) = pairs(&cutout.features, &f, &good, 0.0, 0.0)?;
    // Seeded k-means, k = boxes + 1 (one cluster for the background).
    let k = (dets.boxes.len() + 1).min(dst.len());
    let data = Array2::from_shape_vec((dst.len(), 2), dst.iter().flat_map(|p| [p.0 as f64, p.1 as f64]).collect()).map_err(|e| e.to_string())?;
    let ds = linfa::DatasetBase::from(data);
    let rng = <rand_xoshiro::Xoshiro256Plus as rand_xoshiro::rand_core::SeedableRng>::seed_from_u64(cfg.seed);
    let model = linfa_clustering::KMeans::params_with_rng(k, rng).max_n_iterations(100).tolerance(1e-4).fit(&ds).map_err(|e| e.to_string())?;
    let labels = model.predict(&ds);
    let mut counts = vec![0usize; k];
    for &l in labels.iter() {
        counts[l] += 1;
    }
    let (big, n_big) = counts.iter().enumerate().max_by_key(|(i, c)| (**c, usize::MAX - i)).map(|(i, c)| (i, *c)).expect("k ≥ 1");
    let c = model.centroids().row(big);
    let (cx, cy) = (c[0] as f32, c[1] as f32);
    // Nearest box to the cluster's mean (distance to its rectangle).
    let dist = |b: &BoundingBox| {
        let dx = (b.x - cx).max(0.0).max(cx - (b.x + b.width));
        let dy = (b.y - cy).max(0.0).max(cy - (b.y + b.height));
        dx.hypot(dy)
    };
    let Some(i) = (0..dets.boxes.len()).filter(|&i| Some(i) != exclude).min_by(|&a, &b| dist(&dets.boxes[a]).total_cmp(&dist(&dets.boxes[b]))) else {
        return Ok(Decision::reject("no box left to choose".into(), method));
    };
    // Gate: the chosen box holds most of the matches (k-means splits one
    // well-matched object into several clusters, so the cluster's own share
    // says little), and the matches inside it agree geometrically.
    let b = &dets.boxes[i];
    let inside: Vec<usize> = (0..dst.len()).filter(|&j| dst[j].0 >= b.x && dst[j].0 < b.x + b.width && dst[j].1 >= b.y && dst[j].1 < b.y + b.height).collect();
    let share = inside.len() as f64 / dst.len() as f64;
    let (a, bb): (Vec<_>, Vec<_>) = inside.iter().map(|&j| (src[j], dst[j])).unzip();
    let (inliers, on_object, h) = verify(cfg, cutout, &a, &bb)?;
    let s = score(cfg, inside.len(), inliers);
    let object = if share < cfg.wild_min_share {
        Err(format!("the box nearest the largest cluster ({n_big} matches) holds {:.0} % of {} matches (need {:.0} %)", share * 100.0, dst.len(), cfg.wild_min_share * 100.0))
    } else if !passes(cfg, cutout, inside.len(), inliers, on_object) {
        Err(format!("nearest box has {} matches, {inliers} inliers, {on_object} off the pictogram (need {}, {}, {})", inside.len(), cfg.min_matches, min_inliers(cfg, cutout), cfg.min_object_inliers))
    } else {
        surround_ok(cfg, cutout, robot, h.as_ref(), &a, &bb)?.and_then(|()| card_owned_by(cutout, h.as_ref(), dets, i)).map(|()| i)
    };
    Ok(Decision { object, method, good_matches: inside.len() as u32, inliers: inliers as u32, score: s, card: None })
}

#[cfg(test)]
mod tests;
