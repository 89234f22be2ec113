//! Scoring a detector against ground truth: detections matched to true
//! boxes at IoU ≥ 0.5, per-class precision and recall, the confusion
//! table, the swap rate (a true pictogram found as another task: the worst
//! error, since it sends the wrong task), and the operating confidence
//! threshold chosen on a validation split.
//!
//! Detections are scored at every threshold of a grid from one inference
//! pass at a low confidence: class-aware NMS keeps the highest-scored box
//! first, so dropping boxes below a threshold after it gives what running
//! at that threshold would.

use std::collections::BTreeMap;

use serde::Serialize;

/// IoU at which a detection finds a true box.
pub const MATCH_IOU: f64 = 0.5;

/// A box `[x, y, w, h]` with its class.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Labelled {
    pub class: u32,
    pub bbox: [f64; 4],
}

/// A detection: class, box and score.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scored {
    pub class: u32,
    pub bbox: [f64; 4],
    pub score: f64,
}

/// One image's truth and detections (all of them, at a low confidence).
#[derive(Debug, Clone, Default)]
pub struct Sample {
    pub truth: Vec<Labelled>,
    pub detections: Vec<Scored>,
}

/// Counts of one scoring: `confusion[t][d]`, where `t` is the true class
/// (`classes` for "no true box": a spurious detection) and `d` the detected
/// class (`classes` for "not detected": a miss).
#[derive(Debug, Clone, PartialEq)]
pub struct Confusion {
    pub classes: usize,
    pub confusion: Vec<Vec<u64>>,
}

impl Confusion {
    pub fn new(classes: usize) -> Self {
        Self { classes, confusion: vec![vec![0; classes + 1]; classes + 1] }
    }

    /// Adds one image at confidence `threshold`: detections greedily
    /// matched, highest score first, to the unmatched true box of greatest
    /// IoU ≥ [`MATCH_IOU`], whatever its class (so a swap is one error of
    /// each kind, not a miss plus a spurious box).
    pub fn add(&mut self, s: &Sample, threshold: f64) {
        self.add_each(s, &vec![threshold; self.classes]);
    }

    /// [`Confusion::add`] with each class at its own threshold.
    pub fn add_each(&mut self, s: &Sample, thresholds: &[f64]) {
        let n = self.classes;
        let mut dets: Vec<&Scored> = s.detections.iter().filter(|d| (d.class as usize) < n && thresholds.get(d.class as usize).is_some_and(|t| d.score >= *t)).collect();
        dets.sort_by(|a, b| b.score.total_cmp(&a.score));
        let mut taken = vec![false; s.truth.len()];
        for d in dets {
            let best =
                s.truth.iter().enumerate().filter(|(i, _)| !taken[*i]).map(|(i, t)| (i, eyerac::schema::iou_xywh(t.bbox, d.bbox))).filter(|(_, v)| *v >= MATCH_IOU).max_by(|a, b| a.1.total_cmp(&b.1));
            match best {
                Some((i, _)) => {
                    taken[i] = true;
                    self.confusion[(s.truth[i].class as usize).min(n)][d.class as usize] += 1;
                }
                None => self.confusion[n][d.class as usize] += 1,
            }
        }
        for (t, _) in s.truth.iter().zip(&taken).filter(|(_, k)| !**k) {
            self.confusion[(t.class as usize).min(n)][n] += 1;
        }
    }

    pub fn true_positives(&self, c: usize) -> u64 {
        self.confusion[c][c]
    }

    /// True boxes of class `c`.
    pub fn instances(&self, c: usize) -> u64 {
        self.confusion[c].iter().sum()
    }

    /// Detections of class `c`.
    pub fn detections(&self, c: usize) -> u64 {
        self.confusion.iter().map(|row| row[c]).sum()
    }

    /// Recall of class `c` (None without true boxes).
    pub fn recall(&self, c: usize) -> Option<f64> {
        let n = self.instances(c);
        (n > 0).then(|| self.true_positives(c) as f64 / n as f64)
    }

    /// Precision of class `c` (None without detections).
    pub fn precision(&self, c: usize) -> Option<f64> {
        let n = self.detections(c);
        (n > 0).then(|| self.true_positives(c) as f64 / n as f64)
    }

    /// True boxes found (IoU ≥ 0.5) as another class, over all true boxes.
    pub fn swap_rate(&self) -> f64 {
        let n = self.classes;
        let total: u64 = (0..n).map(|c| self.instances(c)).sum();
        let swaps: u64 = (0..n).flat_map(|t| (0..n).filter(move |&d| d != t).map(move |d| (t, d))).map(|(t, d)| self.confusion[t][d]).sum();
        if total > 0 { swaps as f64 / total as f64 } else { 0.0 }
    }

    /// Over all classes: (precision, recall).
    pub fn overall(&self) -> (f64, f64) {
        let n = self.classes;
        let tp: u64 = (0..n).map(|c| self.true_positives(c)).sum();
        let det: u64 = (0..n).map(|c| self.detections(c)).sum();
        let inst: u64 = (0..n).map(|c| self.instances(c)).sum();
        (if det > 0 { tp as f64 / det as f64 } else { 0.0 }, if inst > 0 { tp as f64 / inst as f64 } else { 0.0 })
    }

    /// The report of this scoring, with class names.
    pub fn report(&self, names: &[String], threshold: f64) -> ScoreReport {
        let per_class = (0..self.classes)
            .map(|c| {
                let name = names.get(c).cloned().unwrap_or_else(|| format!("class-{c}"));
                (name, ClassScore { instances: self.instances(c), detections: self.detections(c), precision: self.precision(c), recall: self.recall(c) })
            })
            .collect();
        let (precision, recall) = self.overall();
        ScoreReport { threshold, precision, recall, swap_rate: self.swap_rate(), per_class, confusion: self.confusion.clone() }
    }

    /// The table a person reads: rows true class, columns detected class.
    pub fn table(&self, names: &[String]) -> String {
        let n = self.classes;
        let label = |i: usize, none: &str| if i < n { names.get(i).cloned().unwrap_or_else(|| format!("class-{i}")) } else { none.to_string() };
        let mut s = format!("{:>14}", "true \\ found");
        for d in 0..=n {
            s += &format!(" {:>8}", truncate(&label(d, "missed"), 8));
        }
        s.push('\n');
        for t in 0..=n {
            s += &format!("{:>14}", truncate(&label(t, "spurious"), 14));
            for d in 0..=n {
                s += &format!(" {:>8}", self.confusion[t][d]);
            }
            s.push('\n');
        }
        s
    }
}

fn truncate(s: &str, n: usize) -> String {
    s.chars().take(n).collect()
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ClassScore {
    pub instances: u64,
    pub detections: u64,
    pub precision: Option<f64>,
    pub recall: Option<f64>,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ScoreReport {
    pub threshold: f64,
    pub precision: f64,
    pub recall: f64,
    /// A fraction of all true boxes.
    pub swap_rate: f64,
    pub per_class: BTreeMap<String, ClassScore>,
    /// Rows: true class then "spurious"; columns: detected class then "missed".
    pub confusion: Vec<Vec<u64>>,
}

/// Scores `samples` at `threshold`.
pub fn score(samples: &[Sample], classes: usize, threshold: f64) -> Confusion {
    let mut c = Confusion::new(classes);
    for s in samples {
        c.add(s, threshold);
    }
    c
}

/// Scores `samples`, each class at its own threshold.
pub fn score_each(samples: &[Sample], classes: usize, thresholds: &[f64]) -> Confusion {
    let mut c = Confusion::new(classes);
    for s in samples {
        c.add_each(s, thresholds);
    }
    c
}

/// The lowest threshold of the grid, up to `base`, for a class whose false
/// detections are safe (the stop pictogram: a card taken for stop halts
/// and sends nothing), the others staying at `base`: the swap rate still
/// within `max_swap_rate` and the class's precision at least
/// `min_precision` (a stop seen where there is none halts the user's
/// task). `base` where no lower one holds.
pub fn lower_threshold(samples: &[Sample], classes: usize, base: f64, class: usize, grid: &[f64], max_swap_rate: f64, min_precision: f64) -> f64 {
    let mut best = base;
    for &t in grid.iter().filter(|t| **t < base) {
        let mut thresholds = vec![base; classes];
        thresholds[class] = t;
        let c = score_each(samples, classes, &thresholds);
        if c.swap_rate() <= max_swap_rate && c.precision(class).is_some_and(|p| p >= min_precision) && t < best {
            best = t;
        }
    }
    best
}

/// The operating threshold, chosen on validation samples: among the grid's
/// thresholds whose swap rate is within `max_swap_rate`, the one with the
/// greatest worst-class min(precision, recall) (the bars hold for every
/// class), ties to the higher threshold (fewer false alarms).
pub fn choose_threshold(samples: &[Sample], classes: usize, grid: &[f64], max_swap_rate: f64) -> Option<f64> {
    let mut best: Option<(f64, f64)> = None;
    for &t in grid {
        let c = score(samples, classes, t);
        if c.swap_rate() > max_swap_rate {
            continue;
        }
        let worst = (0..classes).filter(|&k| c.instances(k) > 0).map(|k| c.precision(k).unwrap_or(0.0).min(c.recall(k).unwrap_or(0.0))).fold(f64::INFINITY, f64::min);
        let worst = if worst.is_finite() { worst } else { 0.0 };
        if best.is_none_or(|(_, w)| worst >= w) {
            best = Some((t, worst));
        }
    }
    best.map(|(t, _)| t)
}

/// The default grid of confidence thresholds.
pub fn threshold_grid() -> Vec<f64> {
    (1..=19).map(|i| i as f64 * 0.05).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn t(class: u32, x: f64) -> Labelled {
        Labelled { class, bbox: [x, 10.0, 20.0, 20.0] }
    }
    fn d(class: u32, x: f64, score: f64) -> Scored {
        Scored { class, bbox: [x, 10.0, 20.0, 20.0], score }
    }

    #[test]
    fn a_safe_class_gets_a_lower_threshold_only_as_far_as_its_precision_and_the_swaps_allow() {
        // Class 1 (stop) found at 0.42 and 0.32; a spurious class-1 box at
        // 0.27 elsewhere; class 0 at 0.9.
        let samples = vec![
            Sample { truth: vec![t(1, 0.0)], detections: vec![d(1, 0.0, 0.42)] },
            Sample { truth: vec![t(1, 0.0)], detections: vec![d(1, 0.0, 0.32)] },
            Sample { truth: vec![t(0, 0.0)], detections: vec![d(0, 0.0, 0.9), d(1, 100.0, 0.27)] },
        ];
        let grid = threshold_grid();
        let lowered = lower_threshold(&samples, 2, 0.5, 1, &grid, 0.005, 0.95);
        assert!((lowered - 0.3).abs() < 1e-9, "down to the second stop, not to the spurious one: {lowered}");
        let c = score_each(&samples, 2, &[0.5, lowered]);
        assert_eq!((c.recall(1), c.precision(1)), (Some(1.0), Some(1.0)));
        // Nothing lower holds: the base stays.
        assert_eq!(lower_threshold(&samples, 2, 0.5, 1, &grid, 0.005, 1.01), 0.5);
    }

    #[test]
    fn a_swap_is_counted_once_as_the_wrong_class_not_as_a_miss_and_a_ghost() {
        let s = Sample { truth: vec![t(0, 0.0), t(1, 100.0), t(2, 200.0)], detections: vec![d(0, 1.0, 0.9), d(2, 101.0, 0.8), d(1, 400.0, 0.7)] };
        let c = score(&[s], 3, 0.5);
        assert_eq!(c.confusion[0][0], 1, "found");
        assert_eq!(c.confusion[1][2], 1, "class 1 found as 2: a swap");
        assert_eq!(c.confusion[3][1], 1, "spurious class-1 box");
        assert_eq!(c.confusion[2][3], 1, "class 2 missed");
        assert!((c.swap_rate() - 1.0 / 3.0).abs() < 1e-12);
        assert_eq!((c.recall(0), c.recall(1), c.recall(2)), (Some(1.0), Some(0.0), Some(0.0)));
        assert_eq!(c.precision(2), Some(0.0));
        assert_eq!(c.precision(0), Some(1.0));
        let table = c.table(&["drink".into(), "eat".into(), "stop".into()]);
        assert!(table.contains("missed") && table.contains("spurious") && table.contains("drink"), "{table}");
    }

    #[test]
    fn a_threshold_drops_low_scores_and_two_detections_never_take_one_box() {
        let s = Sample { truth: vec![t(0, 0.0)], detections: vec![d(0, 0.0, 0.9), d(0, 2.0, 0.6), d(0, 300.0, 0.3)] };
        let at_half = score(std::slice::from_ref(&s), 1, 0.5);
        assert_eq!((at_half.true_positives(0), at_half.detections(0)), (1, 2), "the duplicate is spurious");
        let at_low = score(&[s], 1, 0.2);
        assert_eq!(at_low.detections(0), 3);
        assert_eq!(at_low.precision(0), Some(1.0 / 3.0));
    }

    #[test]
    fn the_threshold_is_chosen_for_the_worst_class_within_the_swap_bound() {
        // Class 0 found at 0.9, a ghost of class 0 at 0.4, class 1 found at 0.6.
        let s = Sample { truth: vec![t(0, 0.0), t(1, 100.0)], detections: vec![d(0, 0.0, 0.9), d(0, 300.0, 0.4), d(1, 100.0, 0.6)] };
        let chosen = choose_threshold(std::slice::from_ref(&s), 2, &threshold_grid(), 0.005).unwrap();
        assert!(chosen > 0.4 && chosen <= 0.6, "{chosen}");
        // A swap above every threshold: nothing qualifies.
        let swapped = Sample { truth: vec![t(0, 0.0)], detections: vec![d(1, 0.0, 0.99)] };
        assert_eq!(choose_threshold(&[swapped], 2, &threshold_grid(), 0.005), None);
    }
}
