//! Pupil world-frame formats (`jpeg`, `bgr`, `gray`, `yuv`) to and from the
//! schema's pixel encodings. `yuv` is planar 4:2:2 full-range (JFIF) YCbCr,
//! as Pupil's MJPEG decoder produces it: Y W×H, then U (W/2)×H, then V (W/2)×H.

use opencv::core::Vector;
use opencv::prelude::*;

use crate::schema::encoding;

/// The four formats `frame_publishing.set_format` accepts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FrameFormat {
    Jpeg,
    Bgr,
    Gray,
    Yuv,
}

impl FrameFormat {
    pub const ALL: [FrameFormat; 4] = [Self::Jpeg, Self::Bgr, Self::Gray, Self::Yuv];
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Jpeg => "jpeg",
            Self::Bgr => "bgr",
            Self::Gray => "gray",
            Self::Yuv => "yuv",
        }
    }
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|f| f.as_str() == s)
    }
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FrameError {
    #[error("unknown frame format `{0}`")]
    UnknownFormat(String),
    #[error("{format} frame of {width}x{height} has {got} bytes, expected {expected}")]
    Size { format: &'static str, width: u32, height: u32, got: usize, expected: usize },
    #[error("yuv 4:2:2 needs an even width, got {0}")]
    OddWidth(u32),
    #[error("frame is {width}x{height}, which is empty or implausibly large")]
    Dimensions { width: u32, height: u32 },
    #[error("jpeg did not decode: {0}")]
    Jpeg(String),
    #[error("jpeg is {got_w}x{got_h}, header says {width}x{height}")]
    JpegSize { width: u32, height: u32, got_w: i32, got_h: i32 },
}

impl FrameError {
    pub fn kind(&self) -> &'static str {
        match self {
            Self::UnknownFormat(_) => "unknown-format",
            Self::Size { .. } => "truncated-frame",
            Self::OddWidth(_) => "odd-width",
            Self::Dimensions { .. } => "bad-dimensions",
            Self::Jpeg(_) | Self::JpegSize { .. } => "bad-jpeg",
        }
    }
}

/// Pixels in one of the schema's encodings (`bgr8` or `mono8`).
#[derive(Debug, Clone, PartialEq)]
pub struct Pixels {
    pub width: u32,
    pub height: u32,
    pub encoding: &'static str,
    pub data: Vec<u8>,
}

// 16k×16k is far beyond any world camera; above it a header is lying.
const MAX_SIDE: u32 = 16_384;

fn check_size(format: &'static str, width: u32, height: u32, got: usize, per_pixel_x2: usize) -> Result<(), FrameError> {
    if width == 0 || height == 0 || width > MAX_SIDE || height > MAX_SIDE {
        return Err(FrameError::Dimensions { width, height });
    }
    // Sides are bounded above, so this cannot overflow; checked all the same.
    let expected = crate::schema::buffer_len(width, height, per_pixel_x2).ok_or(FrameError::Dimensions { width, height })? / 2;
    if got != expected {
        return Err(FrameError::Size { format, width, height, got, expected });
    }
    Ok(())
}

fn clamp_u8(v: f32) -> u8 {
    v.round().clamp(0.0, 255.0) as u8
}

/// Decodes a Pupil frame blob into `bgr8` (jpeg, bgr, yuv) or `mono8` (gray).
/// Takes the blob by value so raw formats move into the image without a copy.
pub fn decode(format: &str, width: u32, height: u32, blob: Vec<u8>) -> Result<Pixels, FrameError> {
    let fmt = FrameFormat::parse(format).ok_or_else(|| FrameError::UnknownFormat(format.into()))?;
    match fmt {
        FrameFormat::Bgr => {
            check_size("bgr", width, height, blob.len(), 6)?;
            Ok(Pixels { width, height, encoding: encoding::BGR8, data: blob })
        }
        FrameFormat::Gray => {
            check_size("gray", width, height, blob.len(), 2)?;
            Ok(Pixels { width, height, encoding: encoding::MONO8, data: blob })
        }
        FrameFormat::Yuv => {
            if !width.is_multiple_of(2) {
                return Err(FrameError::OddWidth(width));
            }
            check_size("yuv", width, height, blob.len(), 4)?;
            Ok(Pixels { width, height, encoding: encoding::BGR8, data: yuv422p_to_bgr(width, height, &blob) })
        }
        FrameFormat::Jpeg => {
            if width == 0 || height == 0 || width > MAX_SIDE || height > MAX_SIDE {
                return Err(FrameError::Dimensions { width, height });
            }
            let mat = opencv::imgcodecs::imdecode(&Vector::<u8>::from_slice(&blob), opencv::imgcodecs::IMREAD_COLOR).map_err(|e| FrameError::Jpeg(e.message))?;
            if mat.empty() {
                return Err(FrameError::Jpeg("empty image".into()));
            }
            if mat.cols() != width as i32 || mat.rows() != height as i32 {
                return Err(FrameError::JpegSize { width, height, got_w: mat.cols(), got_h: mat.rows() });
            }
            let data = mat.data_bytes().map_err(|e| FrameError::Jpeg(e.message))?.to_vec();
            Ok(Pixels { width, height, encoding: encoding::BGR8, data })
        }
    }
}

fn yuv422p_to_bgr(width: u32, height: u32, yuv: &[u8]) -> Vec<u8> {
    let (w, h) = (width as usize, height as usize);
    let (y_plane, chroma) = yuv.split_at(w * h);
    let (u_plane, v_plane) = chroma.split_at(w / 2 * h);
    let mut out = vec![0u8; w * h * 3];
    for row in 0..h {
        for col in 0..w {
            let y = y_plane[row * w + col] as f32;
            let c = row * (w / 2) + col / 2;
            let cb = u_plane[c] as f32 - 128.0;
            let cr = v_plane[c] as f32 - 128.0;
            let o = 3 * (row * w + col);
            out[o] = clamp_u8(y + 1.772 * cb);
            out[o + 1] = clamp_u8(y - 0.344_136 * cb - 0.714_136 * cr);
            out[o + 2] = clamp_u8(y + 1.402 * cr);
        }
    }
    out
}

fn luma(b: u8, g: u8, r: u8) -> f32 {
    0.114 * b as f32 + 0.587 * g as f32 + 0.299 * r as f32
}

/// Encodes `bgr8` pixels in a Pupil format (what Pupil Capture publishes).
pub fn encode(format: FrameFormat, width: u32, height: u32, bgr: &[u8], jpeg_quality: i32) -> Result<Vec<u8>, FrameError> {
    check_size("bgr", width, height, bgr.len(), 6)?;
    let (w, h) = (width as usize, height as usize);
    Ok(match format {
        FrameFormat::Bgr => bgr.to_vec(),
        FrameFormat::Gray => bgr.chunks_exact(3).map(|p| clamp_u8(luma(p[0], p[1], p[2]))).collect(),
        FrameFormat::Yuv => {
            if !width.is_multiple_of(2) {
                return Err(FrameError::OddWidth(width));
            }
            let mut out = vec![0u8; 2 * w * h];
            let (y_plane, chroma) = out.split_at_mut(w * h);
            let (u_plane, v_plane) = chroma.split_at_mut(w / 2 * h);
            for row in 0..h {
                for pair in 0..w / 2 {
                    let (mut cb, mut cr) = (0.0, 0.0);
                    for k in 0..2 {
                        let col = 2 * pair + k;
                        let p = &bgr[3 * (row * w + col)..3 * (row * w + col) + 3];
                        let (b, g, r) = (p[0] as f32, p[1] as f32, p[2] as f32);
                        let y = luma(p[0], p[1], p[2]);
                        y_plane[row * w + col] = clamp_u8(y);
                        cb += -0.168_736 * r - 0.331_264 * g + 0.5 * b;
                        cr += 0.5 * r - 0.418_688 * g - 0.081_312 * b;
                    }
                    u_plane[row * (w / 2) + pair] = clamp_u8(cb / 2.0 + 128.0);
                    v_plane[row * (w / 2) + pair] = clamp_u8(cr / 2.0 + 128.0);
                }
            }
            out
        }
        FrameFormat::Jpeg => {
            let mat = crate::cvmat::view(bgr, width, height, 3).map_err(|e| FrameError::Jpeg(e.to_string()))?;
            let mut buf = Vector::<u8>::new();
            let params = Vector::<i32>::from_slice(&[opencv::imgcodecs::IMWRITE_JPEG_QUALITY, jpeg_quality]);
            opencv::imgcodecs::imencode(".jpg", &mat, &mut buf, &params).map_err(|e| FrameError::Jpeg(e.message))?;
            buf.to_vec()
        }
    })
}
