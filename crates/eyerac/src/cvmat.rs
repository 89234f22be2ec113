//! Pixel buffers seen as OpenCV matrices, without copying: one place for the
//! row-major, interleaved layout every image in this project has.

use opencv::boxed_ref::BoxedRef;
use opencv::core::Mat;

use crate::schema::{Image, encoding};

/// OpenCV's sample photographs (Debian package opencv-doc, installed by
/// scripts/setup): the matcher's tests and the simulator's textures.
pub const OPENCV_DATA: &str = "/usr/share/doc/opencv-doc/examples/data";

/// `height` rows of `width` pixels of `channels` interleaved bytes.
pub fn view(data: &[u8], width: u32, height: u32, channels: i32) -> Result<BoxedRef<'_, Mat>, String> {
    let expected = usize::try_from(channels).ok().and_then(|c| crate::schema::buffer_len(width, height, c));
    if expected != Some(data.len()) {
        return Err(format!("{} bytes for {width}x{height}x{channels}", data.len()));
    }
    let (h, w) = (height as i32, width as i32);
    match channels {
        1 => Mat::new_rows_cols_with_bytes::<u8>(h, w, data),
        3 => Mat::new_rows_cols_with_bytes::<opencv::core::Vec3b>(h, w, data),
        n => return Err(format!("{n} channels: only 1 or 3")),
    }
    .map_err(|e| e.message)
}

/// A validated image's pixels (bgr8/rgb8: 3 channels, mono8: 1).
pub fn image_view(image: &Image) -> Result<BoxedRef<'_, Mat>, String> {
    image.validate().map_err(|e| e.to_string())?;
    let channels = match encoding::bytes_per_pixel(&image.encoding) {
        Some(n @ (1 | 3)) => n as i32,
        _ => return Err(format!("no 8-bit matrix for a {} image", image.encoding)),
    };
    view(image.data.as_slice(), image.width, image.height, channels)
}
