//! `eyerac-detect eval`: a shipped ONNX model through `eyerac::detector` on
//! views rendered from seeds no training used, scored against their truth.
//!
//! Pictograms run on the region of interest a simulated gaze would give
//! (the scene simulator's Pupil accuracy and jitter); objects on the whole
//! robot frame. The operating threshold is chosen on the validation seeds
//! and then applied to the report seeds. A second pictogram set is not
//! ray-traced: the printed pictograms warped by random homographies onto
//! real photographs the scenes never show.

use std::path::{Path, PathBuf};

use eyerac::catalog::Catalog;
use eyerac::detector::{Detector, roi_window};
use eyerac::schema::{Image, encoding};
use eyerac_evaluation::detector::{Confusion, Labelled, Sample, Scored, choose_threshold, lower_threshold, score_each, threshold_grid};
use eyerac_sim::scene::export::{DatasetKind, crop_bgr, crop_labels, labelled, render_view, sample_view};
use eyerac_sim::scene::spec::{ObjectLibrary, SceneSpec};
use eyerac_sim::scene::texture::{photo_path, read_photo};
use eyerac_sim::seeds::SeedRegistry;
use eyre::{WrapErr, eyre};
use opencv::core::{Mat, Point2f, Scalar, Size, Vector};
use opencv::prelude::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

pub struct EvalSetup {
    pub kind: DatasetKind,
    pub roi_px: u32,
    pub templates: Vec<SceneSpec>,
    pub lib: ObjectLibrary,
    pub catalog: Catalog,
    pub icons: PathBuf,
    pub registry: SeedRegistry,
    /// The Pupil accuracy offset (°) and per-sample jitter σ (°) of the
    /// scene simulator's gaze.
    pub bias_deg: f64,
    pub jitter_deg: f64,
}

fn bgr_image(width: u32, height: u32, bgr: Vec<u8>) -> Image {
    Image { width, height, encoding: encoding::BGR8.into(), data: arrow_buffer::Buffer::from_vec(bgr), ..Image::default() }
}

fn as_f64(b: [u32; 4]) -> [f64; 4] {
    b.map(|v| v as f64)
}

/// Where the scene simulator's gaze lands when the user looks at the
/// centre of `b`: a per-look offset of the tracker's accuracy in a random
/// direction and one sample's jitter.
fn gaze_at(rng: &mut ChaCha8Rng, b: [u32; 4], fx: f64, fy: f64, bias_deg: f64, jitter_deg: f64) -> [f64; 2] {
    let ang = rng.random_range(0.0..std::f64::consts::TAU);
    let mag = bias_deg * rng.random_range(0.7..1.3);
    let n = Normal::new(0.0, jitter_deg.max(0.0)).expect("σ ≥ 0");
    let (dx, dy) = (mag * ang.cos() + n.sample(rng), mag * ang.sin() + n.sample(rng));
    [b[0] as f64 + b[2] as f64 / 2.0 + dx.to_radians().tan() * fx, b[1] as f64 + b[3] as f64 / 2.0 + dy.to_radians().tan() * fy]
}

fn detect(det: &mut Detector, img: &Image, times_ms: &mut Vec<f64>) -> eyre::Result<Vec<Scored>> {
    let t0 = std::time::Instant::now();
    let found = det.detect(img).map_err(|e| eyre!(e))?;
    times_ms.push(t0.elapsed().as_secs_f64() * 1e3);
    Ok(found.into_iter().map(|(b, c)| Scored { class: c, bbox: [b.x as f64, b.y as f64, b.width as f64, b.height as f64], score: b.confidence as f64 }).collect())
}

/// Samples of the ray-traced views of seed range `range` until every class
/// has `instances` true boxes (or `max_frames` frames were rendered).
pub fn rendered_samples(s: &EvalSetup, det: &mut Detector, range: &str, instances: u64, max_frames: u64, times_ms: &mut Vec<f64>) -> eyre::Result<(Vec<Sample>, u64)> {
    let r = s.registry.range(range)?;
    let photos = s.registry.photos_for(&r).to_vec();
    let classes = det.names.len();
    let mut counts = vec![0u64; classes];
    let mut samples = Vec::new();
    let mut frames = 0;
    while frames < max_frames && counts.iter().any(|&c| c < instances) {
        let seed = r.seed(range, frames)?;
        frames += 1;
        let mut v = sample_view(seed, s.kind, &s.templates, &s.lib, &s.catalog, &s.icons, &photos).map_err(|e| eyre!(e))?;
        let (bgr, truth) = render_view(&mut v, s.kind, seed).map_err(|e| eyre!(e))?;
        let labels = labelled(&truth, s.kind);
        let mut add = |sample: Sample, counts: &mut Vec<u64>| {
            for t in &sample.truth {
                if let Some(c) = counts.get_mut(t.class as usize) {
                    *c += 1;
                }
            }
            samples.push(sample);
        };
        match s.kind {
            DatasetKind::Objects => {
                let dets = detect(det, &bgr_image(truth.width, truth.height, bgr), times_ms)?;
                let truth = labels.iter().map(|(c, _, b)| Labelled { class: *c, bbox: as_f64(*b) }).collect();
                add(Sample { truth, detections: dets }, &mut counts);
            }
            DatasetKind::Pictograms => {
                let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x6A2E_0000);
                let (fx, fy) = (v.camera.intrinsics.fx, v.camera.intrinsics.fy);
                // Up to two looks a frame, at pictograms of the rarest classes first.
                let mut order: Vec<usize> = (0..labels.len()).collect();
                order.sort_by_key(|&k| counts.get(labels[k].0 as usize).copied().unwrap_or(u64::MAX));
                for &k in order.iter().take(2) {
                    let g = gaze_at(&mut rng, labels[k].2, fx, fy, s.bias_deg, s.jitter_deg);
                    let Some(roi) = roi_window(g, s.roi_px, truth.width, truth.height) else { continue };
                    let crop = bgr_image(roi[2], roi[3], crop_bgr(&bgr, truth.width, roi));
                    let dets = detect(det, &crop, times_ms)?;
                    let truth = crop_labels(&labels, roi).into_iter().map(|(c, b)| Labelled { class: c, bbox: as_f64(b) }).collect();
                    add(Sample { truth, detections: dets }, &mut counts);
                }
            }
        }
    }
    Ok((samples, frames))
}

/// Each catalog task's printed card (its class id and BGR image).
fn card_mats(s: &EvalSetup) -> eyre::Result<Vec<(u32, Mat)>> {
    use eyerac_sim::scene::pictogram::texture;
    s.catalog
        .tasks
        .iter()
        .enumerate()
        .map(|(i, t)| {
            let tex = texture(t, &s.icons).map_err(|e| eyre!(e))?;
            let bgr: Vec<u8> = tex.data.iter().flat_map(|p| p.map(|v| v.round().clamp(0.0, 255.0) as u8)).collect();
            let m = Mat::new_rows_cols_with_data(tex.height as i32, (tex.width * 3) as i32, &bgr)?.reshape(3, tex.height as i32)?.try_clone()?;
            Ok((i as u32, m))
        })
        .collect()
}

/// The report range's photographs (surfaces no training scene shows), at 1280×720.
fn report_photos(s: &EvalSetup) -> eyre::Result<Vec<Mat>> {
    let report = s.registry.range("detector-test")?;
    s.registry
        .photos_for(&report)
        .iter()
        .map(|p| {
            let path = photo_path(p, Path::new(".")).map_err(|e| eyre!(e))?;
            let t = read_photo(&path, None).map_err(|e| eyre!(e))?;
            let bgr: Vec<u8> = t.data.iter().flat_map(|p| p.map(|v| v as u8)).collect();
            let m = Mat::new_rows_cols_with_data(t.height as i32, (t.width * 3) as i32, &bgr)?.reshape(3, t.height as i32)?.try_clone()?;
            let mut big = Mat::default();
            opencv::imgproc::resize(&m, &mut big, Size::new(1280, 720), 0.0, 0.0, opencv::imgproc::INTER_LINEAR)?;
            Ok(big)
        })
        .collect()
}

/// Pictogram detection time against the cards in view: for each count,
/// `repeats` squares of `s.roi_px` cut from report photographs, each with
/// that many catalog cards of `CROWD_CARD_PX` pasted on a grid. Per count:
/// (count, p50 ms, p95 ms, share of the cards found at IoU ≥ 0.5 with their class).
pub fn crowd(s: &EvalSetup, det: &mut Detector, counts: &[usize], repeats: usize) -> eyre::Result<Vec<(usize, f64, f64, f64)>> {
    const CROWD_CARD_PX: i32 = 44;
    let (cards, photos) = (card_mats(s)?, report_photos(s)?);
    let side = s.roi_px as i32;
    let mut rng = ChaCha8Rng::seed_from_u64(0xC20D);
    let mut out = Vec::new();
    for &n in counts {
        let cols = (n as f64).sqrt().ceil().max(1.0) as i32;
        let cell = side / cols;
        if cell < CROWD_CARD_PX {
            return Err(eyre!("{n} cards of {CROWD_CARD_PX} px do not fit a {side} px square"));
        }
        let (mut ms, mut found, mut placed) = (Vec::new(), 0u64, 0u64);
        for _ in 0..repeats {
            let photo = &photos[rng.random_range(0..photos.len())];
            let (x0, y0) = (rng.random_range(0..1280 - side), rng.random_range(0..720 - side));
            let mut square = Mat::roi(photo, opencv::core::Rect::new(x0, y0, side, side))?.try_clone()?;
            let mut truth = Vec::new();
            for k in 0..n as i32 {
                let (class, card) = &cards[rng.random_range(0..cards.len())];
                let (cx, cy) = ((k % cols) * cell + (cell - CROWD_CARD_PX) / 2, (k / cols) * cell + (cell - CROWD_CARD_PX) / 2);
                let mut small = Mat::default();
                opencv::imgproc::resize(card, &mut small, Size::new(CROWD_CARD_PX, CROWD_CARD_PX), 0.0, 0.0, opencv::imgproc::INTER_AREA)?;
                small.copy_to(&mut Mat::roi_mut(&mut square, opencv::core::Rect::new(cx, cy, CROWD_CARD_PX, CROWD_CARD_PX))?)?;
                truth.push((*class, [cx as f64, cy as f64, CROWD_CARD_PX as f64, CROWD_CARD_PX as f64]));
            }
            let img = bgr_image(side as u32, side as u32, square.data_bytes()?.to_vec());
            let t0 = std::time::Instant::now();
            let dets = det.detect(&img).map_err(|e| eyre!(e))?;
            ms.push(t0.elapsed().as_secs_f64() * 1e3);
            placed += truth.len() as u64;
            found += truth.iter().filter(|(c, b)| dets.iter().any(|(d, dc)| dc == c && eyerac::schema::iou_xywh(d.xywh().map(f64::from), *b) >= 0.5)).count() as u64;
        }
        ms.sort_by(f64::total_cmp);
        out.push((n, ms[ms.len() / 2], ms[((ms.len() - 1) as f64 * 0.95) as usize], found as f64 / placed.max(1) as f64));
    }
    Ok(out)
}

/// The printed pictograms warped onto real photographs: `count` crops, each
/// one card of a random task seen at up to 60° and 35–110 px wide, under a
/// random exposure, blur and noise, inside a region of interest around
/// simulated gaze. Photographs from the report pool: no scene shows them.
pub fn real_photo_samples(s: &EvalSetup, det: &mut Detector, count: u64, times_ms: &mut Vec<f64>) -> eyre::Result<Vec<Sample>> {
    let (cards, photos) = (card_mats(s)?, report_photos(s)?);
    let report = s.registry.range("detector-test")?;
    let mut rng = ChaCha8Rng::seed_from_u64(report.first ^ 0x0EA1_F070);
    let mut out = Vec::new();
    for _ in 0..count {
        let (class, card) = &cards[rng.random_range(0..cards.len())];
        let mut frame = photos[rng.random_range(0..photos.len())].try_clone()?;
        // The card's corners: a square turned in the image plane and
        // foreshortened along a random axis (tilt up to 60°).
        let side = rng.random_range(35.0..110.0f64);
        let (cx, cy) = (rng.random_range(side..1280.0 - side), rng.random_range(side..720.0 - side));
        let (roll, axis) = (rng.random_range(-0.5..0.5f64), rng.random_range(0.0..std::f64::consts::PI));
        let squash = rng.random_range(0.0f64..60.0).to_radians().cos();
        let corners: Vec<Point2f> = [(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)]
            .iter()
            .map(|&(x, y)| {
                let (x, y) = (x * side, y * side);
                // Foreshorten along `axis`, then roll.
                let (u, w) = (x * axis.cos() + y * axis.sin(), -x * axis.sin() + y * axis.cos());
                let u = u * squash;
                let (x, y) = (u * axis.cos() - w * axis.sin(), u * axis.sin() + w * axis.cos());
                Point2f::new((cx + x * roll.cos() - y * roll.sin()) as f32, (cy + x * roll.sin() + y * roll.cos()) as f32)
            })
            .collect();
        let n = card.cols() as f32;
        let src: Vector<Point2f> = [Point2f::new(0.0, 0.0), Point2f::new(n, 0.0), Point2f::new(n, n), Point2f::new(0.0, n)].into_iter().collect();
        let dst: Vector<Point2f> = corners.iter().copied().collect();
        let h = opencv::imgproc::get_perspective_transform(&src, &dst, opencv::core::DECOMP_LU)?;
        let mut warped = Mat::default();
        opencv::imgproc::warp_perspective(card, &mut warped, &h, Size::new(1280, 720), opencv::imgproc::INTER_LINEAR, opencv::core::BORDER_CONSTANT, Scalar::all(0.0))?;
        let white = Mat::new_rows_cols_with_default(card.rows(), card.cols(), opencv::core::CV_8UC1, Scalar::all(255.0))?;
        let mut mask = Mat::default();
        opencv::imgproc::warp_perspective(&white, &mut mask, &h, Size::new(1280, 720), opencv::imgproc::INTER_NEAREST, opencv::core::BORDER_CONSTANT, Scalar::all(0.0))?;
        warped.copy_to_masked(&mut frame, &mask)?;
        // Exposure, optics blur and sensor noise.
        let mut lit = Mat::default();
        frame.convert_to(&mut lit, -1, rng.random_range(0.55..1.25), rng.random_range(-25.0..25.0))?;
        let mut blurred = Mat::default();
        let sigma = rng.random_range(0.3..1.8);
        opencv::imgproc::gaussian_blur(&lit, &mut blurred, Size::new(0, 0), sigma, sigma, opencv::core::BORDER_DEFAULT)?;
        let mut bgr = blurred.data_bytes()?.to_vec();
        let noise = Normal::new(0.0, rng.random_range(1.0..6.0)).expect("σ > 0");
        for p in bgr.iter_mut() {
            *p = (*p as f64 + noise.sample(&mut rng)).round().clamp(0.0, 255.0) as u8;
        }
        let xs = corners.iter().map(|p| p.x as f64);
        let ys = corners.iter().map(|p| p.y as f64);
        let (x0, x1) = (xs.clone().fold(f64::INFINITY, f64::min), xs.fold(f64::NEG_INFINITY, f64::max));
        let (y0, y1) = (ys.clone().fold(f64::INFINITY, f64::min), ys.fold(f64::NEG_INFINITY, f64::max));
        let bbox = [x0.floor() as u32, y0.floor() as u32, (x1 - x0).ceil() as u32, (y1 - y0).ceil() as u32];
        let g = gaze_at(&mut rng, bbox, 829.4, 799.6, s.bias_deg, s.jitter_deg);
        let Some(roi) = roi_window(g, s.roi_px, 1280, 720) else { continue };
        let crop = bgr_image(roi[2], roi[3], crop_bgr(&bgr, 1280, roi));
        let dets = detect(det, &crop, times_ms)?;
        let truth = crop_labels(&[(*class, String::new(), bbox)], roi).into_iter().map(|(c, b)| Labelled { class: c, bbox: as_f64(b) }).collect();
        out.push(Sample { truth, detections: dets });
    }
    Ok(out)
}

/// The pictogram whose false detections are safe (a card taken for it
/// halts, it sends nothing) and whose misses are not: its threshold may go
/// lower than the others', as far as its precision allows.
pub const SAFE_CLASS: &str = "stop";
/// The precision the safe class keeps at its lower threshold (validation).
pub const SAFE_CLASS_MIN_PRECISION: f64 = 0.95;

/// The threshold chosen on validation, then every figure at it.
pub struct Evaluation {
    pub threshold: f64,
    /// Classes with a threshold of their own (lower), by name.
    pub per_class: Vec<(String, f64)>,
    pub val_frames: u64,
    pub test_frames: u64,
    pub test: Confusion,
    pub real_photo: Option<Confusion>,
}

pub fn run(s: &EvalSetup, det: &mut Detector, instances: u64, max_frames: u64, real_photos: u64, times_ms: &mut Vec<f64>) -> eyre::Result<Evaluation> {
    let classes = det.names.len();
    let (val, val_frames) = rendered_samples(s, det, "detector-val", instances / 2, max_frames / 2, times_ms).wrap_err("validation views")?;
    let max_swap = if s.kind == DatasetKind::Pictograms { 0.005 } else { 1.0 };
    let threshold = choose_threshold(&val, classes, &threshold_grid(), max_swap).unwrap_or(0.5);
    let mut thresholds = vec![threshold; classes];
    let mut per_class = Vec::new();
    if let Some(k) = det.names.iter().position(|n| n == SAFE_CLASS).filter(|_| s.kind == DatasetKind::Pictograms) {
        let t = lower_threshold(&val, classes, threshold, k, &threshold_grid(), max_swap, SAFE_CLASS_MIN_PRECISION);
        if t < threshold {
            thresholds[k] = t;
            per_class.push((SAFE_CLASS.to_string(), t));
        }
    }
    let (test, test_frames) = rendered_samples(s, det, "detector-test", instances, max_frames, times_ms).wrap_err("test views")?;
    let real_photo = if s.kind == DatasetKind::Pictograms && real_photos > 0 { Some(score_each(&real_photo_samples(s, det, real_photos, times_ms)?, classes, &thresholds)) } else { None };
    Ok(Evaluation { threshold, per_class, val_frames, test_frames, test: score_each(&test, classes, &thresholds), real_photo })
}
