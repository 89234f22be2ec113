//! The robot's image as the matcher reads it, and what one decision would
//! otherwise compute twice: each box's crop features and framed cards, the
//! cards of the whole image.

use std::cell::RefCell;
use std::collections::HashMap;
use std::rc::Rc;

use opencv::core::{Mat, Point2f, Rect, Vector};
use opencv::prelude::*;

use super::*;

/// The part of `img` inside `b`, clamped; None when too small.
pub(super) fn crop(img: &Mat, b: &BoundingBox, min_px: f32) -> Result<Option<(Mat, f32, f32)>, MatchError> {
    let (w, h) = (img.cols() as f32, img.rows() as f32);
    let x0 = b.x.max(0.0).floor();
    let y0 = b.y.max(0.0).floor();
    let x1 = (b.x + b.width).min(w).ceil();
    let y1 = (b.y + b.height).min(h).ceil();
    if !(x1 - x0 >= min_px && y1 - y0 >= min_px) {
        return Ok(None);
    }
    let roi = Mat::roi(img, Rect::new(x0 as i32, y0 as i32, (x1 - x0) as i32, (y1 - y0) as i32))?;
    Ok(Some((roi.try_clone()?, x0, y0)))
}

/// The robot image as the matcher needs it: gray for features, colour (when
/// given a bgr8 image) for the surround check; and what one decision would
/// otherwise compute twice (the card rule is tried in comparative, then in
/// the wild; the cutout's features are detected beside it). A view serves
/// one cutout: its framed cards were turned and compared to that cutout's.
pub struct RobotView<'a> {
    pub(super) gray: std::borrow::Cow<'a, Mat>,
    pub(super) colour: Option<&'a Mat>,
    /// Each box's framed cards, by box index.
    pub(super) framed: RefCell<HashMap<usize, Vec<FramedCard>>>,
    /// Every card found by its frame anywhere in the image, once a
    /// decision needs them (the rivals of a card that decides).
    pub(super) all_cards: RefCell<Option<Rc<Vec<card::Quad>>>>,
    /// Each card's best turn against the cutout's card (`best_turn`), by
    /// its corners' bits: the rivals of a decision are turned once.
    pub(super) turns: RefCell<HashMap<[u32; 16], Option<(f64, card::Quad, [f64; 9])>>>,
    /// Features of robot crops, by region (its bits).
    pub(super) crops: RefCell<HashMap<[u32; 4], Rc<Option<(Features, f32, f32)>>>>,
}

impl<'a> RobotView<'a> {
    pub fn of(robot: &'a Mat) -> Result<Self, MatchError> {
        let (gray, colour) = if robot.channels() != 3 {
            (std::borrow::Cow::Borrowed(robot), None)
        } else {
            let mut g = Mat::default();
            opencv::imgproc::cvt_color_def(robot, &mut g, opencv::imgproc::COLOR_BGR2GRAY)?;
            (std::borrow::Cow::Owned(g), Some(robot))
        };
        Ok(Self { gray, colour, framed: RefCell::default(), all_cards: RefCell::default(), turns: RefCell::default(), crops: RefCell::default() })
    }

    /// The cards of the whole image, found tile by tile (a card's frame is
    /// too thin to find at the native scale of the whole image), each once.
    pub(super) fn all_cards(&self) -> Result<Rc<Vec<card::Quad>>, MatchError> {
        if let Some(c) = self.all_cards.borrow().as_ref() {
            return Ok(c.clone());
        }
        let found = Rc::new(card::find_cards_in_image(&self.gray)?);
        *self.all_cards.borrow_mut() = Some(found.clone());
        Ok(found)
    }

    /// `crop_features` of region `b`, once per region.
    pub(super) fn crop(&self, cfg: &MatcherConfig, b: &BoundingBox) -> Result<Rc<Option<(Features, f32, f32)>>, MatchError> {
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
pub(super) fn scale_keypoints(f: Features, k: f32) -> Result<Features, MatchError> {
    let mut kps = Vector::new();
    for kp in f.keypoints.iter() {
        let mut kp = kp;
        kp.set_pt(Point2f::new(kp.pt().x * k, kp.pt().y * k));
        kp.set_size(kp.size() * k);
        kps.push(kp);
    }
    Ok(Features { keypoints: kps, descriptors: f.descriptors })
}

/// Features of a robot box's crop (clamped to the image; scaled up first
/// when small), in crop pixels, and the crop's origin; None when the box is
/// too small to match.
pub fn crop_features(cfg: &MatcherConfig, gray: &Mat, b: &BoundingBox) -> Result<Option<(Features, f32, f32)>, MatchError> {
    let Some((img, x0, y0)) = crop(gray, b, cfg.min_box_px)? else { return Ok(None) };
    let short = img.cols().min(img.rows()) as f32;
    let k = if short < cfg.upscale_to_px { cfg.upscale_to_px / short } else { 1.0 };
    let f = if k > 1.0 {
        let mut big = Mat::default();
        opencv::imgproc::resize(&img, &mut big, opencv::core::Size::new(0, 0), k as f64, k as f64, opencv::imgproc::INTER_LINEAR)?;
        scale_keypoints(detect(cfg.detector, &big)?, 1.0 / k)?
    } else {
        detect(cfg.detector, &img)?
    };
    Ok(Some((f, x0, y0)))
}

/// Features of the whole robot image, for the in-the-wild fallback.
pub fn frame_features(cfg: &MatcherConfig, gray: &Mat) -> Result<Features, MatchError> {
    detect(cfg.detector, gray)
}
