//! The matcher's card finder (`eyerac::matcher::card`) measured alone: of
//! the cards a camera sees whole, which it finds by their frame — in the
//! robot's whole image (as the matcher searches it for a card's rivals),
//! around the card's object's box (as it searches each box the task takes)
//! and in the user's view around the pictogram's box (as the cutout's card
//! is found). Where the robot misses the card it sees, no card decides and
//! the looser match rules refuse most looks (docs/matcher.md).

use crate::EvalError;
use eyerac::cvmat;
use eyerac::matcher::card::{self, Quad};
use eyerac::matcher::{card_in_cutout, cards_near_box};
use eyerac::schema::BoundingBox;
use eyerac_sim::scene::random_case::lookable;
use eyerac_sim::scene::scenario::Scenario;
use eyerac_sim::scene::truth::PictogramTruth;
use opencv::core::Mat;
use serde::Serialize;

/// One card the camera sees whole, and whether the finder found it.
#[derive(Serialize, Clone, Debug)]
pub struct CardSeen {
    /// `robot-box` (around its object's box), `robot-image` (the whole
    /// image) or `user` (around its pictogram's box).
    pub view: &'static str,
    pub object: String,
    pub task: String,
    /// The longer side of the card's bounds, px.
    pub side_px: f64,
    /// Its shortest side over its longest: 1 face-on, less the more slanted.
    pub aspect: f64,
    pub found: bool,
    /// The found card's largest corner error at its best turn, px.
    pub corner_err_px: Option<f64>,
    /// The true corners, px.
    #[serde(skip)]
    pub quad: Quad,
}

/// A scenario's first frames, searched: the cards seen, the quads found in
/// the robot's image where no card is, and both gray images.
pub struct CardsOfCase {
    pub cards: Vec<CardSeen>,
    pub robot_spurious: usize,
    /// The search of the robot's whole image, ms.
    pub image_search_ms: f64,
    pub robot_gray: Mat,
    pub user_gray: Mat,
}

/// A found quad is the true card when its centre lies within a quarter of
/// the card's side of the true centre and its size is within a third.
pub fn same_card(found: &Quad, truth: &Quad) -> bool {
    let (fx, fy) = card::centre_of(found);
    let (tx, ty) = card::centre_of(truth);
    let (fs, ts) = (card::side_of(found), card::side_of(truth));
    (fx - tx).hypot(fy - ty) <= 0.25 * ts && fs >= 0.67 * ts && fs <= 1.5 * ts
}

/// The largest corner distance at the best of the four turns, px.
pub fn corner_error(found: &Quad, truth: &Quad) -> f64 {
    (0..4)
        .map(|turn| {
            let f = card::turned(found, turn);
            (0..4).map(|i| ((f[i].0 - truth[i].0).hypot(f[i].1 - truth[i].1)) as f64).fold(0.0, f64::max)
        })
        .fold(f64::INFINITY, f64::min)
}

fn quad_of(t: &PictogramTruth) -> Option<Quad> {
    t.corners_px.map(|c| c.map(|p| (p[0] as f32, p[1] as f32)))
}

fn aspect_of(q: &Quad) -> f64 {
    let sides: Vec<f32> = (0..4).map(|i| (q[(i + 1) % 4].0 - q[i].0).hypot(q[(i + 1) % 4].1 - q[i].1)).collect();
    let (lo, hi) = sides.iter().fold((f32::MAX, 0.0f32), |(lo, hi), &s| (lo.min(s), hi.max(s)));
    if hi > 0.0 { (lo / hi) as f64 } else { 0.0 }
}

fn gray_of(bgr: &[u8], width: u32, height: u32) -> Result<Mat, EvalError> {
    let view = cvmat::view(bgr, width, height, 3)?;
    let mut gray = Mat::default();
    opencv::imgproc::cvt_color_def(&view, &mut gray, opencv::imgproc::COLOR_BGR2GRAY)?;
    Ok(gray)
}

/// Framed cards only: the stop card has no frame (it is found by its shape).
fn framed(t: &PictogramTruth) -> bool {
    t.task != "stop"
}

fn seen(view: &'static str, t: &PictogramTruth, q: &Quad, hit: Option<&Quad>) -> CardSeen {
    CardSeen {
        view,
        object: t.object_id.clone(),
        task: t.task.clone(),
        side_px: card::side_of(q) as f64,
        aspect: aspect_of(q),
        found: hit.is_some(),
        corner_err_px: hit.map(|f| corner_error(f, q)),
        quad: *q,
    }
}

/// The finder on robot frame 0 and user frame 0 of `s`: every framed card
/// the robot sees whole (in view, ≥ 90 % unoccluded), searched around its
/// object's box (the scene truth's, as the simulated detector gives it)
/// and in the whole image; every card the user can look at, as the
/// matcher finds the cutout's card around its pictogram's box
/// (`card_in_cutout`: the box grown by 15 %, a quad of 0.3–1.5 × its area).
pub fn cards_of_case(s: &Scenario) -> Result<CardsOfCase, EvalError> {
    let robot = s.render_robot(0, 0.0)?;
    let robot_gray = gray_of(&robot.color_bgr, robot.truth.width, robot.truth.height)?;
    let t0 = std::time::Instant::now();
    let found = card::find_cards_in_image(&robot_gray)?;
    let image_search_ms = t0.elapsed().as_secs_f64() * 1e3;
    let truths: Vec<Quad> = robot.truth.pictograms.iter().filter_map(quad_of).collect();
    let robot_spurious = found.iter().filter(|f| !truths.iter().any(|t| same_card(f, t))).count();
    let mut cards = Vec::new();
    for t in robot.truth.pictograms.iter().filter(|t| framed(t) && t.fully_in_view && t.visible_fraction >= 0.9) {
        let Some(q) = quad_of(t) else { continue };
        cards.push(seen("robot-image", t, &q, found.iter().find(|f| same_card(f, &q))));
        let Some(b) = robot.truth.objects.iter().find(|o| o.id == t.object_id).and_then(|o| o.bbox) else { continue };
        let near = cards_near_box(&robot_gray, &box_of(b))?;
        cards.push(seen("robot-box", t, &q, near.iter().find(|f| same_card(f, &q))));
    }
    let (bgr, truth) = s.render_user(0, 0.0)?;
    let user_gray = gray_of(&bgr, truth.width, truth.height)?;
    for t in truth.pictograms.iter().filter(|t| framed(t) && lookable(t)) {
        let (Some(q), Some(b)) = (quad_of(t), t.bbox) else { continue };
        let card = card_in_cutout(&user_gray, &box_of(b))?;
        cards.push(seen("user", t, &q, card.as_ref().filter(|f| same_card(f, &q))));
    }
    Ok(CardsOfCase { cards, robot_spurious, image_search_ms, robot_gray, user_gray })
}

fn box_of(b: [u32; 4]) -> BoundingBox {
    BoundingBox { x: b[0] as f32, y: b[1] as f32, width: b[2] as f32, height: b[3] as f32, label: String::new(), confidence: 1.0 }
}

/// The share of `view`'s cards found, %; None where there is none.
pub fn found_pct(cards: &[CardSeen], view: &str) -> Option<f64> {
    let n = cards.iter().filter(|c| c.view == view).count();
    (n > 0).then(|| 100.0 * cards.iter().filter(|c| c.view == view && c.found).count() as f64 / n as f64)
}
