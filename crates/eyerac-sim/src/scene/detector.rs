//! The simulated detector: what a trained pictogram or object detector
//! would report on a simulated frame, taken from the frame's ground truth
//! (the same boxes the YOLO training sets are labelled with), with optional
//! misses and box jitter.
//!
//! It stands in for the YOLO operators in the embedded default while no
//! trained model exists, so the gaze cursor, matcher, localizer and robot
//! run on simulated frames. It only decides *where the boxes are*: which
//! robot box is the user's object is still the matcher's feature-matching
//! decision, exactly as behind YOLO. Its messages say what they are
//! (`Detections.model` starts with `scene-truth`), and it never runs on
//! real hardware: it needs the simulator's ground truth.

use crate::SimError;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

use super::export::{DatasetKind, labelled};
use super::truth::FrameTruth;
use eyerac::schema::{BoundingBox, Detections, FrameRef};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimulatedDetector {
    pub kind: DatasetKind,
    /// Share of boxes left out, each independently (a detector's misses).
    pub miss_rate: f64,
    /// Standard deviation of each box edge's displacement, pixels.
    pub jitter_px: f64,
    /// Misses and jitter are a function of (seed, frame index, box): the
    /// same run gives the same detections.
    pub seed: u64,
}

impl SimulatedDetector {
    pub fn new(kind: DatasetKind) -> Self {
        Self { kind, miss_rate: 0.0, jitter_px: 0.0, seed: 1 }
    }

    pub fn validate(self) -> Result<Self, SimError> {
        if !(0.0..1.0).contains(&self.miss_rate) {
            return Err(SimError::invalid(format!("miss rate {}", self.miss_rate), "out of [0, 1)"));
        }
        if !(self.jitter_px.is_finite() && self.jitter_px >= 0.0) {
            return Err(SimError::invalid(format!("box jitter {} px", self.jitter_px), "must be finite and ≥ 0"));
        }
        Ok(self)
    }

    /// The name downstream sees in `Detections.model`.
    pub fn model_name(&self) -> String {
        let kind = match self.kind {
            DatasetKind::Pictograms => "pictograms",
            DatasetKind::Objects => "objects",
        };
        format!("scene-truth {kind} (miss {:.2}, jitter {:.1} px, seed {})", self.miss_rate, self.jitter_px, self.seed)
    }

    /// Detections of the frame `truth` describes, tagged with `frame` (the
    /// frame reference the image itself carries, so consumers pair them).
    pub fn detect(&self, truth: &FrameTruth, frame: FrameRef) -> Detections {
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed ^ frame.frame_index.wrapping_mul(0x9E37_79B9_7F4A_7C15));
        let jitter = Normal::new(0.0, self.jitter_px).expect("validated: finite, ≥ 0");
        let (w, h) = (truth.width as f32, truth.height as f32);
        let mut d = Detections { frame, image_width: truth.width, image_height: truth.height, model: self.model_name(), ..Default::default() };
        for (class_id, label, b) in labelled(truth, self.kind) {
            // Both draws every box, so one box's miss does not move the others' jitter.
            let missed = rng.random::<f64>() < self.miss_rate;
            let e: [f32; 4] = std::array::from_fn(|_| jitter.sample(&mut rng) as f32);
            if missed {
                continue;
            }
            let x0 = (b[0] as f32 + e[0]).clamp(0.0, w);
            let y0 = (b[1] as f32 + e[1]).clamp(0.0, h);
            let x1 = ((b[0] + b[2]) as f32 + e[2]).clamp(0.0, w);
            let y1 = ((b[1] + b[3]) as f32 + e[3]).clamp(0.0, h);
            if x1 - x0 < 1.0 || y1 - y0 < 1.0 {
                continue; // jittered away
            }
            d.boxes.push(BoundingBox { x: x0, y: y0, width: x1 - x0, height: y1 - y0, confidence: 1.0, label });
            d.class_ids.push(class_id);
        }
        d
    }
}
