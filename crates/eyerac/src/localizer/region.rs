//! Depth samples and the regions of the colour image they are sorted by.

use super::*;

#[derive(Debug, Clone, Copy)]
pub(super) struct Sample {
    /// Depth-grid position.
    pub(super) col: u32,
    pub(super) row: u32,
    /// Colour-camera frame.
    pub(super) p: V3,
    /// Colour pixel.
    pub(super) px: [f64; 2],
}

#[derive(Debug, Clone, Copy)]
pub(super) struct Rect {
    pub(super) x0: f64,
    pub(super) y0: f64,
    pub(super) x1: f64,
    pub(super) y1: f64,
}

impl Rect {
    pub(super) fn contains(&self, p: [f64; 2]) -> bool {
        p[0] >= self.x0 && p[0] < self.x1 && p[1] >= self.y0 && p[1] < self.y1
    }
    pub(super) fn grown(&self, by: f64, w: f64, h: f64) -> Rect {
        let (gx, gy) = ((self.x1 - self.x0) * by, (self.y1 - self.y0) * by);
        Rect { x0: (self.x0 - gx).max(0.0), y0: (self.y0 - gy).max(0.0), x1: (self.x1 + gx).min(w), y1: (self.y1 + gy).min(h) }
    }
    pub(super) fn area(&self) -> f64 {
        (self.x1 - self.x0).max(0.0) * (self.y1 - self.y0).max(0.0)
    }
}

/// A convex quadrilateral in colour pixels (TL, TR, BR, BL), grown about
/// its centre.
#[derive(Debug, Clone, Copy)]
pub(super) struct Quad(pub(super) [[f64; 2]; 4]);

impl Quad {
    pub(super) fn grown(q: &[[f32; 2]; 4], by: f64) -> Option<Quad> {
        let q = q.map(|p| [p[0] as f64, p[1] as f64]);
        if !q.iter().flatten().all(|v| v.is_finite()) {
            return None;
        }
        let c = [q.iter().map(|p| p[0]).sum::<f64>() / 4.0, q.iter().map(|p| p[1]).sum::<f64>() / 4.0];
        Some(Quad(q.map(|p| [c[0] + (p[0] - c[0]) * (1.0 + 2.0 * by), c[1] + (p[1] - c[1]) * (1.0 + 2.0 * by)])))
    }
    /// Inside: on the same side of all four edges (either winding).
    pub(super) fn contains(&self, p: [f64; 2]) -> bool {
        let side = |i: usize| {
            let (a, b) = (self.0[i], self.0[(i + 1) % 4]);
            (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
        };
        let s = [side(0), side(1), side(2), side(3)];
        s.iter().all(|&v| v >= 0.0) || s.iter().all(|&v| v <= 0.0)
    }
}
