//! The model's output read as boxes: decoding, per-class thresholds and
//! non-maximum suppression.

use super::*;

/// One decoded candidate, in model-input pixels (centre, size).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Candidate {
    pub cx: f32,
    pub cy: f32,
    pub w: f32,
    pub h: f32,
    pub score: f32,
    pub class: u32,
}

impl Candidate {
    fn xywh(&self) -> [f64; 4] {
        [self.cx - self.w / 2.0, self.cy - self.h / 2.0, self.w, self.h].map(f64::from)
    }

    fn iou(&self, o: &Candidate) -> f32 {
        crate::schema::iou_xywh(self.xywh(), o.xywh()) as f32
    }
}

/// `name=score,name=score` (e.g. `stop=0.4`) as per-class thresholds; each
/// score in (0, 1]. The setting: `YOLO_CLASS_CONFIDENCE`.
pub fn parse_class_confidence(s: &str) -> Result<Vec<(String, f32)>, SettingError> {
    let bad = |p: &str| SettingError::new("YOLO_CLASS_CONFIDENCE", p, "class=score, each score in (0, 1]");
    s.split(',')
        .map(str::trim)
        .filter(|p| !p.is_empty())
        .map(|p| {
            let (name, v) = p.split_once('=').ok_or_else(|| bad(p))?;
            let v: f32 = v.trim().parse().map_err(|_| bad(p))?;
            if !(v > 0.0 && v <= 1.0) {
                return Err(bad(p));
            }
            Ok((name.trim().to_string(), v))
        })
        .collect()
}

/// Decodes a `[1, 4 + nc, n]` head output (row-major) into candidates whose
/// best class score reaches `confidence`.
pub fn decode(output: &[f32], shape: &[i64], confidence: f32) -> Result<Vec<Candidate>, DetectorError> {
    let bad = |why: String| DetectorError::OutputShape { shape: shape.to_vec(), why };
    let [1, rows, n] = shape else { return Err(bad("expected [1, 4 + classes, candidates]".into())) };
    let (rows, n) = (usize::try_from(*rows).unwrap_or(0), usize::try_from(*n).unwrap_or(0));
    if rows < 5 || rows.checked_mul(n) != Some(output.len()) {
        return Err(bad(format!("{} values", output.len())));
    }
    let at = |r: usize, i: usize| output[r * n + i];
    let mut out = Vec::new();
    for i in 0..n {
        let (mut best, mut class) = (f32::NEG_INFINITY, 0);
        for c in 0..rows - 4 {
            let s = at(4 + c, i);
            if s > best {
                best = s;
                class = c;
            }
        }
        if best >= confidence && best.is_finite() {
            let cand = Candidate { cx: at(0, i), cy: at(1, i), w: at(2, i), h: at(3, i), score: best, class: class as u32 };
            if [cand.cx, cand.cy, cand.w, cand.h].iter().all(|v| v.is_finite()) && cand.w > 0.0 && cand.h > 0.0 {
                out.push(cand);
            }
        }
    }
    Ok(out)
}

/// Class-aware non-maximum suppression: highest score first; a box is
/// dropped when it overlaps a kept box of the same class by more than `iou`.
pub fn nms(mut c: Vec<Candidate>, iou: f32, max: usize) -> Vec<Candidate> {
    c.sort_by(|a, b| b.score.total_cmp(&a.score).then(a.class.cmp(&b.class)));
    let mut keep: Vec<Candidate> = Vec::new();
    for cand in c {
        if keep.len() >= max {
            break;
        }
        if keep.iter().all(|k| k.class != cand.class || k.iou(&cand) <= iou) {
            keep.push(cand);
        }
    }
    keep
}
