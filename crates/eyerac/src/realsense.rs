//! What a live Intel RealSense camera reports, in this project's schema —
//! kept here, free of librealsense, so that it is tested everywhere; the
//! capture itself is `nodes/realsense-source` with `--features live`.
//!
//! Two conventions differ from librealsense's: pixel centres are at
//! `i + 0.5` here (librealsense: at `i`), so the principal point moves by
//! half a pixel; and librealsense's extrinsic rotation is column-major.

use nalgebra as na;

use crate::schema::{CameraInfo, DepthImage, FrameRef, Image, Intrinsics, Quaternion, Transform, Vector3, encoding};

/// A stream's intrinsics as librealsense gives them (`rs2_intrinsics`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DeviceIntrinsics {
    pub width: u32,
    pub height: u32,
    pub fx: f32,
    pub fy: f32,
    pub ppx: f32,
    pub ppy: f32,
    /// librealsense's model name (`none`, `brown_conrady`, …).
    pub model: &'static str,
    pub coeffs: [f32; 5],
}

impl DeviceIntrinsics {
    pub fn to_schema(&self) -> Intrinsics {
        Intrinsics {
            width: self.width,
            height: self.height,
            fx: self.fx as f64,
            fy: self.fy as f64,
            ppx: self.ppx as f64 + 0.5,
            ppy: self.ppy as f64 + 0.5,
            model: self.model.into(),
            coeffs: self.coeffs.iter().map(|&c| c as f64).collect(),
        }
    }
}

/// `rs2_extrinsics` (rotation column-major, translation in metres) as the
/// transform that maps points of the first stream's frame into the second's.
pub fn transform_of_extrinsics(rotation: [f32; 9], translation: [f32; 3]) -> Result<Transform, String> {
    let m = na::Matrix3::from_column_slice(&rotation.map(|v| v as f64));
    if !m.iter().all(|v| v.is_finite()) || (m.transpose() * m - na::Matrix3::identity()).norm() > 1e-3 || m.determinant() < 0.0 {
        return Err(format!("extrinsic rotation {rotation:?} is not a rotation"));
    }
    let q = na::UnitQuaternion::from_matrix(&m);
    let c = q.coords;
    Ok(Transform {
        translation: Vector3 { x: translation[0] as f64, y: translation[1] as f64, z: translation[2] as f64 },
        rotation: Quaternion { x: c.x, y: c.y, z: c.z, w: c.w },
    })
}

/// The camera model a live device reports; `depth_scale`: metres per depth unit.
pub fn camera_info(camera_id: &str, color: &DeviceIntrinsics, depth: &DeviceIntrinsics, depth_to_color: Transform, depth_scale: f32, timestamp: f64) -> Result<CameraInfo, String> {
    if !(depth_scale > 0.0 && depth_scale.is_finite()) {
        return Err(format!("depth scale {depth_scale} is not a scale"));
    }
    Ok(CameraInfo { camera_id: camera_id.into(), color: color.to_schema(), depth: depth.to_schema(), depth_to_color, depth_scale, base_to_camera: None, timestamp })
}

/// The rows of a frame buffer (`stride` bytes apart, possibly padded) as a
/// tightly packed image of `bytes_per_pixel`; an error for a short buffer.
pub fn packed_rows(data: &[u8], width: u32, height: u32, stride: usize, bytes_per_pixel: usize) -> Result<Vec<u8>, String> {
    let row = width as usize * bytes_per_pixel;
    if stride < row {
        return Err(format!("stride {stride} < row of {row} bytes"));
    }
    let need = if height == 0 { 0 } else { stride * (height as usize - 1) + row };
    if data.len() < need {
        return Err(format!("{} bytes for {width}x{height} with stride {stride} (need {need})", data.len()));
    }
    if stride == row {
        return Ok(data[..row * height as usize].to_vec());
    }
    Ok((0..height as usize).flat_map(|r| data[r * stride..r * stride + row].iter().copied()).collect())
}

/// A bgr8 colour frame.
pub fn color_image(data: &[u8], width: u32, height: u32, stride: usize, frame: FrameRef) -> Result<Image, String> {
    let data = packed_rows(data, width, height, stride, 3)?;
    Ok(Image { width, height, encoding: encoding::BGR8.into(), data: arrow_buffer::Buffer::from_vec(data), frame })
}

/// A z16 depth frame (little-endian units of `depth_scale` metres).
pub fn depth_image(data: &[u8], width: u32, height: u32, stride: usize, depth_scale: f32, frame: FrameRef) -> Result<DepthImage, String> {
    let data = packed_rows(data, width, height, stride, 2)?;
    let d = DepthImage { width, height, encoding: encoding::MONO16.into(), data: arrow_buffer::Buffer::from_vec(data), depth_scale, frame };
    d.validate().map_err(|e| e.to_string())?;
    Ok(d)
}

/// Device timestamps come in milliseconds; the schema's are seconds.
pub fn device_seconds(ms: f64) -> f64 {
    ms / 1e3
}

#[cfg(test)]
mod tests {
    use super::*;

    fn d435_color() -> DeviceIntrinsics {
        DeviceIntrinsics { width: 640, height: 480, fx: 615.0, fy: 615.5, ppx: 319.5, ppy: 239.5, model: "inverse_brown_conrady", coeffs: [0.0; 5] }
    }

    #[test]
    fn principal_point_moves_to_pixel_centres() {
        let i = d435_color().to_schema();
        assert_eq!((i.ppx, i.ppy), (320.0, 240.0));
        assert_eq!(i.model, "inverse_brown_conrady");
        assert_eq!(i.coeffs.len(), 5);
        // The lens accepts what the device reports.
        crate::localizer::lens::Lens::new(&i).unwrap();
    }

    #[test]
    fn extrinsics_are_read_column_major() {
        // 90° about z: column-major [c, s, 0, -s, c, 0, 0, 0, 1].
        let t = transform_of_extrinsics([0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0], [0.015, 0.0, 0.0]).unwrap();
        let q = na::UnitQuaternion::from_quaternion(na::Quaternion::new(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z));
        let x = q * na::Vector3::x();
        assert!((x - na::Vector3::y()).norm() < 1e-6, "x maps to {x}");
        assert_eq!(t.translation.x, 0.015f32 as f64);
        assert!(transform_of_extrinsics([2.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0], [0.0; 3]).is_err());
        assert!(transform_of_extrinsics([-1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0], [0.0; 3]).is_err(), "a mirror is no rotation");
    }

    #[test]
    fn padded_rows_are_packed_and_short_buffers_refused() {
        let data: Vec<u8> = (0..2 * 8).map(|i| i as u8).collect();
        assert_eq!(packed_rows(&data, 2, 2, 8, 3).unwrap(), vec![0, 1, 2, 3, 4, 5, 8, 9, 10, 11, 12, 13]);
        assert!(packed_rows(&data[..10], 2, 2, 8, 3).is_err());
        assert!(packed_rows(&data, 3, 2, 8, 3).is_err(), "stride shorter than a row");
        let img = color_image(&data[..12], 2, 2, 6, FrameRef::default()).unwrap();
        img.validate().unwrap();
        let d = depth_image(&[1, 0, 2, 0, 9, 9, 3, 0, 4, 0, 9, 9], 2, 2, 6, 0.001, FrameRef::default()).unwrap();
        assert_eq!((d.raw_at(0, 0), d.raw_at(1, 0), d.raw_at(0, 1), d.raw_at(1, 1)), (Some(1), Some(2), Some(3), Some(4)));
        assert!(camera_info("robot", &d435_color(), &d435_color(), transform_of_extrinsics([1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0], [0.0; 3]).unwrap(), 0.0, 0.0).is_err());
    }
}
