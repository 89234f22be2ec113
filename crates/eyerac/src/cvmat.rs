//! Pixel buffers seen as OpenCV matrices, without copying: one place for the
//! row-major, interleaved layout every image in this project has.

use opencv::boxed_ref::BoxedRef;
use opencv::core::Mat;

use crate::schema::{Image, SchemaError, encoding};

/// OpenCV's sample photographs (Debian package opencv-doc, installed by
/// scripts/setup): the matcher's tests and the simulator's textures.
pub const OPENCV_DATA: &str = "/usr/share/doc/opencv-doc/examples/data";

/// Pixels OpenCV cannot be given as they are.
#[derive(Debug, thiserror::Error)]
pub enum MatError {
    #[error(transparent)]
    Image(#[from] SchemaError),
    #[error("{len} bytes for {width}x{height}x{channels}")]
    Size { len: usize, width: u32, height: u32, channels: i32 },
    #[error("{0} channels: only 1 or 3")]
    Channels(i32),
    #[error("no 8-bit matrix for a {0} image")]
    Encoding(String),
    #[error("OpenCV: {}", .0.message)]
    OpenCv(#[from] opencv::Error),
}

/// `height` rows of `width` pixels of `channels` interleaved bytes.
pub fn view(data: &[u8], width: u32, height: u32, channels: i32) -> Result<BoxedRef<'_, Mat>, MatError> {
    let expected = usize::try_from(channels).ok().and_then(|c| crate::schema::buffer_len(width, height, c));
    if expected != Some(data.len()) {
        return Err(MatError::Size { len: data.len(), width, height, channels });
    }
    let (h, w) = (height as i32, width as i32);
    Ok(match channels {
        1 => Mat::new_rows_cols_with_bytes::<u8>(h, w, data),
        3 => Mat::new_rows_cols_with_bytes::<opencv::core::Vec3b>(h, w, data),
        n => return Err(MatError::Channels(n)),
    }?)
}

/// A validated image's pixels (bgr8/rgb8: 3 channels, mono8: 1).
pub fn image_view(image: &Image) -> Result<BoxedRef<'_, Mat>, MatError> {
    image.validate()?;
    let channels = match encoding::bytes_per_pixel(&image.encoding) {
        Some(n @ (1 | 3)) => n as i32,
        _ => return Err(MatError::Encoding(image.encoding.clone())),
    };
    view(image.data.as_slice(), image.width, image.height, channels)
}
