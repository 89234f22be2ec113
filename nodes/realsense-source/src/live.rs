//! Live capture from an Intel RealSense D4xx (`--features live`): colour
//! (bgr8) and depth (z16) at the asked resolution and rate, the device's
//! intrinsics, depth→colour extrinsics and depth scale. Conversions are
//! `eyerac::realsense` (tested without the SDK); this is only the device.
//! The connection follows `eyerac::realsense::Link`: a device that is not
//! there yet, or drops off the USB (2 s without a frame), is opened again
//! with a growing pause, and the node stays up meanwhile (no crash loop
//! under its restart policy; the gaze cursor tells the user the robot
//! camera is lost, and back).

use std::collections::HashSet;
use std::ffi::CString;
use std::time::Duration;

use dora_node_api::{DoraNode, Event, EventStream, TryRecvError};
use eyerac::clock::host_now;
use eyerac::realsense::{DeviceIntrinsics, Link, LinkStep, LiveSettings, camera_info, color_image, depth_image, device_seconds, transform_of_extrinsics};
use eyerac::schema::FrameRef;
use eyerac::telemetry::Counters;
use eyerac_node::send;
use eyre::{Context as _, bail, eyre};
use realsense_rust::base::Rs2Intrinsics;
use realsense_rust::config::Config;
use realsense_rust::context::Context;
use realsense_rust::frame::{ColorFrame, DepthFrame, FrameEx};
use realsense_rust::kind::{Rs2CameraInfo, Rs2DistortionModel, Rs2Format, Rs2StreamKind};
use realsense_rust::pipeline::InactivePipeline;

/// The stream's intrinsics; an unknown distortion model (a newer SDK) is
/// an error, not a panic (`Rs2Intrinsics::distortion` would unwrap it).
fn intrinsics(i: &Rs2Intrinsics) -> eyre::Result<DeviceIntrinsics> {
    let raw = i.0.model as i32;
    let models = [
        (Rs2DistortionModel::None, "none"),
        (Rs2DistortionModel::BrownConrady, "brown_conrady"),
        (Rs2DistortionModel::BrownConradyModified, "modified_brown_conrady"),
        (Rs2DistortionModel::BrownConradyInverse, "inverse_brown_conrady"),
        (Rs2DistortionModel::FThetaFisheye, "ftheta"),
        (Rs2DistortionModel::KannalaBrandt, "kannala_brandt4"),
    ];
    let model = models.iter().find(|(m, _)| *m as i32 == raw).map(|(_, n)| *n).ok_or_else(|| eyre!("unknown distortion model {raw}"))?;
    Ok(DeviceIntrinsics { width: i.width() as u32, height: i.height() as u32, fx: i.fx(), fy: i.fy(), ppx: i.ppx(), ppy: i.ppy(), model, coeffs: i.0.coeffs })
}

/// The opened device: before dora is joined, so that a missing or
/// misconfigured camera is reported first.
pub struct Camera {
    pipe: realsense_rust::pipeline::ActivePipeline,
    color_k: DeviceIntrinsics,
    depth_k: DeviceIntrinsics,
    color_from_depth: eyerac::schema::Transform,
}

pub fn open(args: &LiveSettings) -> eyre::Result<Camera> {
    let ctx = Context::new().map_err(|e| eyre!("RealSense context: {e}"))?;
    let devices = ctx.query_devices(HashSet::new());
    if devices.is_empty() {
        bail!("no RealSense device found (is it plugged in, and are librealsense's udev rules installed?)");
    }
    for d in &devices {
        let info = |k| d.info(k).map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
        eprintln!("realsense-source: found {} serial {} firmware {}", info(Rs2CameraInfo::Name), info(Rs2CameraInfo::SerialNumber), info(Rs2CameraInfo::FirmwareVersion));
    }
    let mut cfg = Config::new();
    if let Some(s) = &args.serial {
        cfg.enable_device_from_serial(&CString::new(s.as_str())?).map_err(|e| eyre!("device {s}: {e}"))?;
    }
    cfg.disable_all_streams()
        .and_then(|c| c.enable_stream(Rs2StreamKind::Color, None, args.color.0, args.color.1, Rs2Format::Bgr8, args.fps))
        .and_then(|c| c.enable_stream(Rs2StreamKind::Depth, None, args.depth.0, args.depth.1, Rs2Format::Z16, args.fps))
        .map_err(|e| eyre!("stream configuration: {e}"))?;
    let pipeline = InactivePipeline::try_from(&ctx).map_err(|e| eyre!("pipeline: {e}"))?;
    let pipe = pipeline.start(Some(cfg)).map_err(|e| eyre!("starting colour {}x{} and depth {}x{} at {} Hz: {e}", args.color.0, args.color.1, args.depth.0, args.depth.1, args.fps))?;
    let streams = pipe.profile().streams();
    let find = |k| streams.iter().find(|s| s.kind() == k).ok_or_else(|| eyre!("the device gave no {k:?} stream"));
    let (cp, dp) = (find(Rs2StreamKind::Color)?, find(Rs2StreamKind::Depth)?);
    let color_k = intrinsics(&cp.intrinsics().map_err(|e| eyre!("colour intrinsics: {e}"))?).wrap_err("colour stream")?;
    let depth_k = intrinsics(&dp.intrinsics().map_err(|e| eyre!("depth intrinsics: {e}"))?).wrap_err("depth stream")?;
    let ex = dp.extrinsics(cp).map_err(|e| eyre!("depth→colour extrinsics: {e}"))?;
    let color_from_depth = transform_of_extrinsics(ex.rotation(), ex.translation()).map_err(|e| eyre!(e))?;
    eprintln!("realsense-source: live colour {}x{} ({}), depth {}x{} ({}), {} Hz", color_k.width, color_k.height, color_k.model, depth_k.width, depth_k.height, depth_k.model, args.fps);
    Ok(Camera { pipe, color_k, depth_k, color_from_depth })
}

/// Streams until the dataflow stops, from `first` (the device opened
/// before the node joined the dataflow, if it was there), opening the
/// device when it is there and again after it drops.
pub fn run(args: &LiveSettings, first: Option<Camera>, node: &mut DoraNode, events: &mut EventStream, counters: &mut Counters) -> eyre::Result<()> {
    let mut link = Link::default();
    let mut told_down = first.is_none(); // the caller said why
    if first.is_some() {
        link.opened(host_now());
    } else {
        link.open_failed(host_now());
    }
    let mut camera = first;
    let mut index = 0u64;
    loop {
        match events.try_recv() {
            Ok(Event::Stop(_)) | Err(TryRecvError::Closed) => break,
            Ok(_) | Err(TryRecvError::Empty) => {}
        }
        match link.step(host_now()) {
            LinkStep::Open => {
                if camera.take().is_some() {
                    eprintln!("realsense-source: no frame for {:.0} s: the device is gone; reopening", link.silent_s);
                    counters.event("device-lost");
                }
                match open(args) {
                    Ok(c) => {
                        link.opened(host_now());
                        if link.reconnects > 0 {
                            eprintln!("realsense-source: reconnected ({} times so far)", link.reconnects);
                            counters.event("reconnected");
                        }
                        camera = Some(c);
                        told_down = false;
                    }
                    Err(e) => {
                        link.open_failed(host_now());
                        counters.event("open-failed");
                        // Once per outage; the retries are quiet.
                        if !told_down {
                            eprintln!("realsense-source: {e:#}; retrying with backoff");
                            told_down = true;
                        }
                    }
                }
                continue;
            }
            LinkStep::Pause => {
                std::thread::sleep(Duration::from_millis(50));
                continue;
            }
            LinkStep::Wait => {}
        }
        let Some(Camera { pipe, color_k, depth_k, color_from_depth }) = camera.as_mut() else { continue };
        let frames = match pipe.wait(Some(Duration::from_millis(500))) {
            Ok(f) => f,
            Err(e) => {
                counters.dropped("no-frame", &e);
                continue;
            }
        };
        let host = host_now();
        link.frame(host);
        let (Some(color), Some(depth)) = (frames.frames_of_type::<ColorFrame>().pop(), frames.frames_of_type::<DepthFrame>().pop()) else {
            counters.dropped("incomplete-frameset", &"colour or depth missing");
            continue;
        };
        let t = device_seconds(color.timestamp());
        let frame = FrameRef { camera_id: args.camera_id.clone(), frame_index: index, timestamp: t, host_timestamp: host };
        index += 1;
        let scale = match depth.depth_units() {
            Ok(s) => s,
            Err(e) => {
                counters.dropped("no-depth-scale", &e);
                continue;
            }
        };
        // SAFETY: the buffers live as long as their frames, which outlive the copies below.
        let color_bytes = unsafe { std::slice::from_raw_parts(color.get_data() as *const _ as *const u8, color.get_data_size()) };
        let depth_bytes = unsafe { std::slice::from_raw_parts(depth.get_data() as *const _ as *const u8, depth.get_data_size()) };
        let image = match color_image(color_bytes, color.width() as u32, color.height() as u32, color.stride(), frame.clone()) {
            Ok(i) => i,
            Err(e) => {
                counters.dropped("bad-color-frame", &e);
                continue;
            }
        };
        let depth_frame = FrameRef { timestamp: device_seconds(depth.timestamp()), ..frame.clone() };
        let depth_image = match depth_image(depth_bytes, depth.width() as u32, depth.height() as u32, depth.stride(), scale, depth_frame) {
            Ok(d) => d,
            Err(e) => {
                counters.dropped("bad-depth-frame", &e);
                continue;
            }
        };
        let info = camera_info(&args.camera_id, color_k, depth_k, color_from_depth.clone(), scale, t).map_err(|e| eyre!(e))?;
        send(node, counters, "color", &image)?;
        send(node, counters, "depth", &depth_image)?;
        send(node, counters, "camera_info", &info)?;
        if let Some(line) = counters.progress() {
            eprintln!("{line}");
        }
    }
    Ok(())
}

/// The node's whole life with a device: tried once before joining the
/// dataflow, so that what is (not) there is said first; the node stays up
/// and retries either way.
pub fn run_node(settings: &LiveSettings) -> eyre::Result<()> {
    let first = match open(settings) {
        Ok(c) => Some(c),
        Err(e) => {
            eprintln!("realsense-source: {e:#}; retrying with backoff");
            None
        }
    };
    let (mut node, mut events) = DoraNode::init_from_env()?;
    let mut counters = Counters::new("realsense-source");
    let r = run(settings, first, &mut node, &mut events, &mut counters);
    println!("{}", counters.summary_line());
    r
}
