//! The cutout of a selection: its gray and colour copies, where its card
//! is (found by its frame), and its features (the card's dropped where the
//! configuration masks it).

use opencv::core::Mat;
use opencv::prelude::*;

use super::*;
use crate::schema::{BoundingBox, Image, encoding};

/// An 8-bit gray copy of an image (bgr8, rgb8, mono8).
pub fn gray(image: &Image) -> Result<Mat, MatchError> {
    let m = crate::cvmat::image_view(image)?;
    let mut out = Mat::default();
    match image.encoding.as_str() {
        encoding::BGR8 => opencv::imgproc::cvt_color_def(&m, &mut out, opencv::imgproc::COLOR_BGR2GRAY)?,
        encoding::RGB8 => opencv::imgproc::cvt_color_def(&m, &mut out, opencv::imgproc::COLOR_RGB2GRAY)?,
        encoding::MONO8 => out = m.try_clone()?,
        other => return Err(MatchError::Encoding(other.to_string())),
    }
    Ok(out)
}

/// A bgr8 copy of a colour image (bgr8, rgb8); None for mono8.
pub fn bgr(image: &Image) -> Result<Option<Mat>, MatchError> {
    let m = crate::cvmat::image_view(image)?;
    let mut out = Mat::default();
    match image.encoding.as_str() {
        encoding::BGR8 => out = m.try_clone()?,
        encoding::RGB8 => opencv::imgproc::cvt_color_def(&m, &mut out, opencv::imgproc::COLOR_RGB2BGR)?,
        encoding::MONO8 => return Ok(None),
        other => return Err(MatchError::Encoding(other.to_string())),
    }
    Ok(Some(out))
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
    pub(super) fn on_card(&self, x: f32, y: f32) -> bool {
        self.card.as_ref().is_some_and(|p| {
            let m = 0.15 * p.width.max(p.height);
            x >= p.x - m && x < p.x + p.width + m && y >= p.y - m && y < p.y + p.height + m
        })
    }
}

/// Features of the cutout; the pictogram's keypoints are dropped when the
/// configuration masks it (`pictogram` in cutout pixels).
pub fn cutout_features(cfg: &MatcherConfig, cutout: &Mat, pictogram: Option<&BoundingBox>) -> Result<Cutout, MatchError> {
    Cutout::card_of(cutout, pictogram)?.with_features(cfg, detect_cutout(cfg, cutout)?)
}

/// The cutout's keypoints and descriptors (gray, in its own pixels), at
/// most `cutout_short_px` short side.
pub(super) fn detect_cutout(cfg: &MatcherConfig, gray: &Mat) -> Result<Features, MatchError> {
    let short = gray.cols().min(gray.rows()) as f32;
    if cfg.cutout_short_px <= 0.0 || short <= cfg.cutout_short_px {
        return detect(cfg.detector, gray);
    }
    let k = cfg.cutout_short_px / short;
    let mut small = Mat::default();
    opencv::imgproc::resize(gray, &mut small, opencv::core::Size::new(0, 0), k as f64, k as f64, opencv::imgproc::INTER_AREA)?;
    scale_keypoints(detect(cfg.detector, &small)?, 1.0 / k)
}

impl Cutout {
    /// The cutout before its features: where its card is.
    pub(super) fn card_of(cutout: &Mat, pictogram: Option<&BoundingBox>) -> Result<Self, MatchError> {
        let card_quad = match pictogram {
            Some(p) => card_in_cutout(cutout, p)?,
            None => None,
        };
        Ok(Cutout { features: Features::empty(), card: pictogram.cloned(), colour: None, card_quad })
    }

    /// With its features `f`, less the card's where the configuration
    /// masks it.
    pub(super) fn with_features(self, cfg: &MatcherConfig, f: Features) -> Result<Self, MatchError> {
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
            kept.keypoints.push(c.features.keypoints.get(i)?);
            kept.descriptors.push_back(&c.features.descriptors.row(i as i32)?)?;
        }
        Ok(Cutout { features: kept, ..c })
    }
}

/// The card found by its frame inside the pictogram's box (grown a little:
/// the box may be tight), the one covering most of the box; None where no
/// frame is found or none covers a third of the box (a card turned in its
/// plane covers half its upright box, less seen slanted). Where the ink as
/// thresholded holds none, it is sought again in the ink closed.
pub fn card_in_cutout(cutout: &Mat, p: &BoundingBox) -> Result<Option<card::Quad>, MatchError> {
    let area = card::signed_area;
    let box_area = p.width * p.height;
    let largest = |ink| -> Result<Option<card::Quad>, MatchError> {
        Ok(card::find_cards_by(cutout, grown(p, 0.15), ink)?
            .into_iter()
            .filter(|q| {
                let a = area(q);
                a >= 0.3 * box_area && a <= 1.5 * box_area
            })
            .max_by(|a, b| area(a).total_cmp(&area(b))))
    };
    // The ink closed only where it found none: the card is known to be in
    // the box, and closing can join a pictogram that nearly touches its
    // frame to it.
    match largest(card::Ink::AsThresholded)? {
        Some(q) => Ok(Some(q)),
        None => largest(card::Ink::Closed),
    }
}

/// The cutout of a selection: features of its gray copy, and its colour
/// where it has one (the surround check needs it).
pub fn cutout_of_image(cfg: &MatcherConfig, image: &Image, pictogram: Option<&BoundingBox>) -> Result<Cutout, MatchError> {
    let c = cutout_features(cfg, &gray(image)?, pictogram)?;
    Ok(match bgr(image)? {
        Some(colour) => c.with_colour(colour),
        None => c,
    })
}

/// The features of a selection's cutout, described before the selection
/// comes (the gaze cursor sends the cutout while its dwell still runs), for
/// `find_object_in_image`.
pub fn describe_cutout(cfg: &MatcherConfig, cutout: &Image) -> Result<Features, MatchError> {
    detect_cutout(cfg, &gray(cutout)?)
}
