//! Where a fixation falls and what is cut around a card: pixels of a
//! normalized position, the card hit, the cutout's bounds and its pixels.

use super::*;

/// Normalized position (origin bottom-left) → pixels (origin top-left) in
/// an image of `width`×`height`; the same for any resolution.
pub fn norm_to_px(norm_x: f64, norm_y: f64, width: u32, height: u32) -> (f64, f64) {
    (norm_x * width as f64, (1.0 - norm_y) * height as f64)
}

/// The pictogram the fixation is on (box grown by `tol` px; the nearest
/// centre wins when boxes overlap), else the point itself.
pub(super) fn hit_test(d: &Detections, f: &Fixation, tol: f64) -> Target {
    let (x, y) = norm_to_px(f.norm_x, f.norm_y, d.image_width, d.image_height);
    d.boxes
        .iter()
        .filter(|b| inside(b, x, y, tol))
        .min_by(|a, b| {
            let distance = |b: &BoundingBox| {
                let (cx, cy) = centre(b);
                (cx - x).hypot(cy - y)
            };
            distance(a).total_cmp(&distance(b))
        })
        .map(|b| Target::Pictogram { task: b.label.clone(), bbox: b.clone() })
        .unwrap_or(Target::Point { x, y })
}

pub(super) fn centre(b: &BoundingBox) -> (f64, f64) {
    (b.x as f64 + b.width as f64 / 2.0, b.y as f64 + b.height as f64 / 2.0)
}

/// Whether pixel (x, y) lies in box `b` grown by `tol` on each side.
pub(super) fn inside(b: &BoundingBox, x: f64, y: f64, tol: f64) -> bool {
    let (x0, y0) = (b.x as f64 - tol, b.y as f64 - tol);
    let (x1, y1) = (b.x as f64 + b.width as f64 + tol, b.y as f64 + b.height as f64 + tol);
    x >= x0 && x < x1 && y >= y0 && y < y1
}

/// The cutout around a pictogram box: grown by `scale` × its width (height)
/// on each side, before clamping (the paper: 2, so the object is inside).
pub fn cutout_bounds(b: &BoundingBox, scale: f64) -> (f32, f32, f32, f32) {
    let (g, gy) = (scale as f32 * b.width, scale as f32 * b.height);
    (b.x - g, b.y - gy, b.x + b.width + g, b.y + b.height + gy)
}

/// Copies the part of `image` inside [x0, x1)×[y0, y1), clamped to the
/// image; None when nothing is left.
pub fn crop(image: &Image, x0: f32, y0: f32, x1: f32, y1: f32) -> Option<(Image, u32, u32)> {
    let bpp = encoding::bytes_per_pixel(&image.encoding)?;
    let cx0 = x0.floor().clamp(0.0, image.width as f32) as u32;
    let cy0 = y0.floor().clamp(0.0, image.height as f32) as u32;
    let cx1 = x1.ceil().clamp(0.0, image.width as f32) as u32;
    let cy1 = y1.ceil().clamp(0.0, image.height as f32) as u32;
    if cx1 <= cx0 || cy1 <= cy0 {
        return None;
    }
    let (w, h) = (cx1 - cx0, cy1 - cy0);
    let stride = image.width as usize * bpp;
    let mut data = Vec::with_capacity(w as usize * h as usize * bpp);
    for row in cy0..cy1 {
        let start = row as usize * stride + cx0 as usize * bpp;
        data.extend_from_slice(image.data.get(start..start + w as usize * bpp)?);
    }
    Some((Image { width: w, height: h, encoding: image.encoding.clone(), data: arrow_buffer::Buffer::from_vec(data), frame: image.frame.clone() }, cx0, cy0))
}
