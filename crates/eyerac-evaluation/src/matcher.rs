//! The matcher on simulated SU cases without the rest of the pipeline:
//! selections cut as the gaze cursor cuts them (around the looked-at card,
//! mid-look), robot frames with **oracle detections** (the scene truth's
//! boxes). Shared by `eyerac-match su` / `calibrate` and the tests.

use crate::EvalError;
use opencv::core::Mat;
use opencv::prelude::*;

use eyerac::schema::{BoundingBox, Detections, Image, encoding};
use eyerac_sim::scene::scenario::Scenario;

/// Successive robot frames of a still camera (each with its own sensor
/// noise), their oracle detections and the object id behind each box.
pub struct OracleRobot {
    pub frames: Vec<Mat>,
    pub detections: Detections,
    pub object_ids: Vec<String>,
}

fn bgr_image(width: u32, height: u32, pixels: Vec<u8>) -> Image {
    Image { width, height, encoding: encoding::BGR8.into(), data: arrow_buffer::Buffer::from_vec(pixels), ..Image::default() }
}

fn bbox(b: [u32; 4], label: &str) -> BoundingBox {
    BoundingBox { x: b[0] as f32, y: b[1] as f32, width: b[2] as f32, height: b[3] as f32, confidence: 1.0, label: label.into() }
}

/// `n` robot frames; boxes of objects at least 30 % visible.
pub fn oracle_robot(s: &Scenario, n: usize) -> Result<OracleRobot, EvalError> {
    let (w, h) = (s.rgbd.color.width, s.rgbd.color.height);
    let mut frames = Vec::new();
    let mut truth = None;
    for j in 0..n.max(1) {
        let r = s.render_robot(j as u64, j as f64 / 15.0)?;
        frames.push(eyerac::cvmat::view(&r.color_bgr, w, h, 3)?.try_clone()?);
        truth.get_or_insert(r.truth);
    }
    let truth = truth.expect("n ≥ 1");
    let objects: Vec<_> = truth.objects.iter().filter(|o| o.bbox.is_some() && o.visible_fraction >= 0.3).collect();
    let detections = Detections {
        boxes: objects.iter().map(|o| bbox(o.bbox.expect("filtered"), &o.class)).collect(),
        class_ids: objects.iter().map(|o| o.class_id).collect(),
        image_width: w,
        image_height: h,
        ..Detections::default()
    };
    Ok(OracleRobot { frames, detections, object_ids: objects.iter().map(|o| o.id.clone()).collect() })
}

/// One selection: the cutout, the card in cutout pixels, the object looked
/// at and the classes its task allows.
pub struct Look {
    pub cutout: Image,
    pub card: BoundingBox,
    pub object_id: String,
    pub allowed: Vec<String>,
}

/// The middle of the first `n` pictogram looks of the gaze script (s).
pub fn look_times(s: &Scenario, n: usize) -> Vec<f64> {
    let looks = &s.spec.gaze.looks;
    let period = s.spec.gaze.period_s();
    let mut times = Vec::new();
    let mut k = 0;
    while times.len() < n && k < 10 * n && !looks.is_empty() {
        let (lp, within) = (k / looks.len(), k % looks.len());
        let start: f64 = lp as f64 * period + looks[..within].iter().map(|l| l.hold_s).sum::<f64>();
        if looks[within].target.starts_with("pictogram:") {
            times.push(start + looks[within].hold_s * 0.6);
        }
        k += 1;
    }
    times
}

/// The user's frame `index` at `t` with the card being looked at; None
/// when no card is in view.
pub struct UserView {
    user: Image,
    card: BoundingBox,
    object_id: String,
    allowed: Vec<String>,
}

pub fn user_view(s: &Scenario, index: u64, t: f64) -> Result<Option<UserView>, EvalError> {
    let (pixels, truth) = s.render_user(index, t)?;
    let intended = truth.gaze.as_ref().map(|g| g.intended.clone()).unwrap_or_default();
    let id = intended.trim_start_matches("pictogram:");
    let Some(p) = truth.pictograms.iter().find(|p| p.object_id == id) else { return Ok(None) };
    let Some(b) = p.bbox else { return Ok(None) };
    let task = s.catalog.task(&p.task).ok_or_else(|| EvalError::invalid(format!("task {}", p.task), "not in the catalog"))?;
    Ok(Some(UserView { user: bgr_image(truth.width, truth.height, pixels), card: bbox(b, &p.task), object_id: id.to_string(), allowed: task.objects.clone() }))
}

impl UserView {
    /// The gaze cursor's cutout at `scale`; None when nothing is left.
    pub fn look(&self, scale: f64) -> Option<Look> {
        let (x0, y0, x1, y1) = eyerac::gaze_cursor::cutout_bounds(&self.card, scale);
        let (cutout, cx, cy) = eyerac::gaze_cursor::crop(&self.user, x0, y0, x1, y1)?;
        let card = BoundingBox { x: self.card.x - cx as f32, y: self.card.y - cy as f32, ..self.card.clone() };
        Some(Look { cutout, card, object_id: self.object_id.clone(), allowed: self.allowed.clone() })
    }
}
