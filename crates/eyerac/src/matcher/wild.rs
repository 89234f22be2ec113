//! In the wild: the cutout against the whole robot image, seeded k-means
//! on the matched keypoints, the largest cluster's box — gated, never
//! ungated (or the card found by its frame, on any box).

use linfa::traits::{Fit, Predict};
use ndarray::Array2;

use super::*;

pub(super) fn in_the_wild(cfg: &MatcherConfig, cutout: &Cutout, allowed: &[String], robot: &RobotView, dets: &Detections, exclude: Option<usize>) -> Result<Decision, MatchError> {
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
    let data = Array2::from_shape_vec((dst.len(), 2), dst.iter().flat_map(|p| [p.0 as f64, p.1 as f64]).collect()).map_err(|e| MatchError::Clustering(e.to_string()))?;
    let ds = linfa::DatasetBase::from(data);
    let rng = <rand_xoshiro::Xoshiro256Plus as rand_xoshiro::rand_core::SeedableRng>::seed_from_u64(cfg.seed);
    let model = linfa_clustering::KMeans::params_with_rng(k, rng).max_n_iterations(100).tolerance(1e-4).fit(&ds).map_err(|e| MatchError::Clustering(e.to_string()))?;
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
    let (inliers, on_object, h) = verify(cfg, cutout, robot, &a, &bb)?;
    let s = score(cfg, inside.len(), inliers);
    let object = if share < cfg.wild_min_share {
        Err(format!("the box nearest the largest cluster ({n_big} matches) holds {:.0} % of {} matches (need {:.0} %)", share * 100.0, dst.len(), cfg.wild_min_share * 100.0))
    } else if !passes(cfg, cutout, inside.len(), inliers, on_object) {
        Err(format!("nearest box has {} matches, {inliers} inliers, {on_object} off the pictogram (need {}, {}, {})", inside.len(), cfg.min_matches, min_inliers(cfg, cutout), cfg.min_object_inliers))
    } else {
        surround_ok(cfg, cutout, robot, h.as_ref(), &a, &bb)?.and_then(|()| card_owned_alone_by(cfg, cutout, h.as_ref(), dets, i)).map(|()| i)
    };
    Ok(Decision { object, method, good_matches: inside.len() as u32, inliers: inliers as u32, score: s, card: None, surround_texture: None })
}
