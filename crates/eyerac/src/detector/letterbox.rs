//! Ultralytics' preprocessing: letterbox to the model's input keeping the
//! aspect ratio, grey (114) padding, RGB, /255.

use super::*;

/// How an image was fitted into the model's input.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Letterbox {
    pub scale: f32,
    pub pad_x: f32,
    pub pad_y: f32,
}

impl Letterbox {
    /// Ultralytics' letterbox: scale to fit, centre, pad.
    pub fn fit(src_w: u32, src_h: u32, dst_w: u32, dst_h: u32) -> (Self, u32, u32) {
        let scale = (dst_w as f32 / src_w as f32).min(dst_h as f32 / src_h as f32);
        let (nw, nh) = ((src_w as f32 * scale).round() as u32, (src_h as f32 * scale).round() as u32);
        let (dw, dh) = ((dst_w - nw.min(dst_w)) as f32 / 2.0, (dst_h - nh.min(dst_h)) as f32 / 2.0);
        (Self { scale, pad_x: (dw - 0.1).round(), pad_y: (dh - 0.1).round() }, nw, nh)
    }
    /// Model-input pixels → source pixels.
    pub fn to_source(&self, x: f32, y: f32) -> (f32, f32) {
        ((x - self.pad_x) / self.scale, (y - self.pad_y) / self.scale)
    }
    pub fn to_input(&self, x: f32, y: f32) -> (f32, f32) {
        (x * self.scale + self.pad_x, y * self.scale + self.pad_y)
    }
}

/// Letterboxes a bgr8/rgb8 image into a CHW RGB f32 tensor of `w`×`h`.
pub fn preprocess(image: &Image, w: u32, h: u32) -> Result<(Vec<f32>, Letterbox), DetectorError> {
    image.validate()?;
    let code = match image.encoding.as_str() {
        encoding::BGR8 => opencv::imgproc::COLOR_BGR2RGB,
        encoding::RGB8 => -1,
        other => return Err(DetectorError::Encoding(other.to_string())),
    };
    let src = crate::cvmat::image_view(image)?;
    let (lb, nw, nh) = Letterbox::fit(image.width, image.height, w, h);
    let mut resized = Mat::default();
    opencv::imgproc::resize(&src, &mut resized, Size::new(nw as i32, nh as i32), 0.0, 0.0, opencv::imgproc::INTER_LINEAR)?;
    let (top, left) = (lb.pad_y as i32, lb.pad_x as i32);
    let mut padded = Mat::default();
    opencv::core::copy_make_border(&resized, &mut padded, top, h as i32 - nh as i32 - top, left, w as i32 - nw as i32 - left, BORDER_CONSTANT, Scalar::all(114.0))?;
    let rgb = if code >= 0 {
        let mut m = Mat::default();
        opencv::imgproc::cvt_color_def(&padded, &mut m, code)?;
        m
    } else {
        padded
    };
    let px = rgb.data_bytes()?;
    let plane = (w * h) as usize;
    let mut t = vec![0f32; 3 * plane];
    for (i, p) in px.chunks_exact(3).enumerate() {
        for c in 0..3 {
            t[c * plane + i] = p[c] as f32 / 255.0;
        }
    }
    Ok((t, lb))
}
