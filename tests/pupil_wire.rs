//! The Pupil source against the simulator over real ZMQ sockets on loopback,
//! and the official Python client (`pupil-core-network-client`) against the
//! simulator, unchanged.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use eyerac::pupil::frames::FrameFormat;
use eyerac::pupil::source::{PupilSource, SourceConfig, SourceEvent};
use eyerac::schema::Image;
use eyerac_sim::capture::{GazeScript, ScriptedWorld, SimConfig, SimServer, WorldCamera, WorldFrames, pattern_pixel};
use eyerac_system_tests::repo_root;

const W: u32 = 320;
const H: u32 = 240;

struct Sim {
    port: u16,
    stop: Arc<AtomicBool>,
    thread: Option<JoinHandle<()>>,
}

impl Sim {
    fn start(port: u16) -> Sim {
        let cfg = || SimConfig {
            remote_port: port,
            world: Box::new(ScriptedWorld::new(WorldFrames::Pattern { width: W, height: H }, GazeScript::centre(), WorldCamera::default(), 1)),
            ..SimConfig::default()
        };
        // Binding can race the previous instance's teardown: retry briefly.
        let mut server = None;
        for _ in 0..50 {
            match SimServer::bind(cfg()) {
                Ok(s) => {
                    server = Some(s);
                    break;
                }
                Err(_) => std::thread::sleep(Duration::from_millis(20)),
            }
        }
        let mut server = server.expect("simulator binds");
        let port = server.remote_port();
        let stop = Arc::new(AtomicBool::new(false));
        let s2 = stop.clone();
        let thread = std::thread::spawn(move || {
            server.run(&s2).expect("simulator runs");
        });
        Sim { port, stop, thread: Some(thread) }
    }

    fn kill(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        if let Some(t) = self.thread.take() {
            t.join().unwrap();
        }
    }
}

impl Drop for Sim {
    fn drop(&mut self) {
        self.kill();
    }
}

fn source(port: u16, format: FrameFormat) -> PupilSource {
    PupilSource::new(SourceConfig { port, format, ..SourceConfig::default() })
}

/// Polls until `n` world frames in `format`'s decoded encoding arrived.
fn frames(src: &mut PupilSource, n: usize, timeout: Duration, want_encoding: &str) -> (Vec<Image>, usize) {
    frames_once(src, n, timeout, want_encoding, |_| true)
}

/// [`frames`], counted from the first frame `settled` accepts.
fn frames_once(src: &mut PupilSource, n: usize, timeout: Duration, want_encoding: &str, settled: impl Fn(&Image) -> bool) -> (Vec<Image>, usize) {
    let start = Instant::now();
    let (mut out, mut buf, mut fixations) = (Vec::new(), Vec::new(), 0);
    while out.len() < n && start.elapsed() < timeout {
        src.poll(Duration::from_millis(20), &mut buf);
        for e in buf.drain(..) {
            match e {
                SourceEvent::World(img) if img.encoding == want_encoding && (!out.is_empty() || settled(&img)) => out.push(img),
                SourceEvent::Fixation(_) => fixations += 1,
                SourceEvent::Dropped { kind, detail } => panic!("dropped {kind}: {detail}"),
                _ => {}
            }
        }
    }
    (out, fixations)
}

fn expected_bgr(index: u64) -> Vec<u8> {
    let mut v = Vec::new();
    for y in 0..H {
        for x in 0..W {
            v.extend_from_slice(&pattern_pixel(x, y, W, H, index));
        }
    }
    v
}

/// Pupil's BGR → gray (BT.601 weights, rounded).
fn gray_of(bgr: &[u8]) -> Vec<u8> {
    bgr.chunks(3).map(|p| (0.114 * p[0] as f32 + 0.587 * p[1] as f32 + 0.299 * p[2] as f32).round() as u8).collect()
}

fn mad(a: &[u8], b: &[u8]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter().zip(b).map(|(x, y)| (*x as f64 - *y as f64).abs()).sum::<f64>() / a.len() as f64
}

#[test]
fn source_decodes_all_four_formats_with_monotonic_timestamps() {
    let sim = Sim::start(0);
    for format in [FrameFormat::Bgr, FrameFormat::Gray, FrameFormat::Yuv, FrameFormat::Jpeg] {
        let mut src = source(sim.port, format);
        let encoding = if format == FrameFormat::Gray { "mono8" } else { "bgr8" };
        // Capture publishes in its default format (jpeg, which also decodes
        // to bgr8) until the source's request for ours takes effect: count
        // from the first frame that is ours (bit-exact for the raw formats).
        // (Under CI load the request was once lost altogether — the sim's
        // own notification subscriber not yet joined; `SimServer::bind`
        // now waits for it.)
        let ours = |img: &Image| {
            let bgr = expected_bgr(img.frame.frame_index);
            match format {
                FrameFormat::Bgr => img.data.as_slice() == &bgr[..],
                FrameFormat::Gray => img.data.as_slice() == &gray_of(&bgr)[..],
                FrameFormat::Yuv => mad(img.data.as_slice(), &bgr) < 2.0,
                FrameFormat::Jpeg => true,
            }
        };
        let (imgs, fixations) = frames_once(&mut src, 20, Duration::from_secs(20), encoding, ours);
        assert_eq!(imgs.len(), 20, "{format:?}: frames arrive in the format asked for");
        assert!(fixations > 0, "{format:?}: fixations arrive with the frames");
        for pair in imgs.windows(2) {
            assert!(pair[1].frame.frame_index > pair[0].frame.frame_index);
            assert!(pair[1].frame.timestamp > pair[0].frame.timestamp);
            assert!(pair[1].frame.host_timestamp > pair[0].frame.host_timestamp);
        }
        for img in &imgs[imgs.len() - 3..] {
            img.validate().unwrap();
            assert_eq!((img.width, img.height, img.frame.camera_id.as_str()), (W, H, "world"));
            let bgr = expected_bgr(img.frame.frame_index);
            // Host time of a frame is close to now (the offset estimate works).
            let age = eyerac::clock::host_now() - img.frame.host_timestamp;
            assert!((-0.05..5.0).contains(&age), "{format:?}: age {age}");
            match format {
                FrameFormat::Bgr => assert_eq!(img.data.as_slice(), &bgr[..]),
                FrameFormat::Gray => assert_eq!(img.data.as_slice(), &gray_of(&bgr)[..]),
                FrameFormat::Yuv => assert!(mad(img.data.as_slice(), &bgr) < 2.0),
                FrameFormat::Jpeg => assert!(mad(img.data.as_slice(), &bgr) < 4.0, "{}", mad(img.data.as_slice(), &bgr)),
            }
        }
    }
}

#[test]
fn source_reconnects_within_two_seconds_after_a_restart() {
    let mut sim = Sim::start(0);
    let port = sim.port;
    let mut src = source(port, FrameFormat::Bgr);
    let (imgs, _) = frames(&mut src, 5, Duration::from_secs(10), "bgr8");
    assert_eq!(imgs.len(), 5);
    sim.kill();
    // Keep polling while Capture is down: no panic, a disconnect is reported.
    let mut buf = Vec::new();
    let down = Instant::now();
    let mut saw_disconnect = false;
    while down.elapsed() < Duration::from_secs(3) {
        src.poll(Duration::from_millis(20), &mut buf);
        saw_disconnect |= buf.drain(..).any(|e| matches!(e, SourceEvent::Disconnected(_)));
    }
    assert!(saw_disconnect);
    assert!(!src.is_connected());
    let _sim = Sim::start(port);
    let restarted = Instant::now();
    let (imgs, _) = frames(&mut src, 1, Duration::from_secs(5), "bgr8");
    let took = restarted.elapsed();
    assert_eq!(imgs.len(), 1, "frames flow again");
    assert!(took < Duration::from_secs(2), "reconnected in {took:?}");
}

#[test]
fn source_survives_no_pupil_capture_at_all() {
    // Nothing listens on this port: connect attempts time out, back off, never panic.
    let mut src = PupilSource::new(SourceConfig {
        port: 9, // discard port: nothing answers Pupil Remote there
        request_timeout: Duration::from_millis(100),
        ..SourceConfig::default()
    });
    let mut buf = Vec::new();
    let start = Instant::now();
    while start.elapsed() < Duration::from_secs(1) {
        src.poll(Duration::from_millis(20), &mut buf);
    }
    assert!(!src.is_connected());
    assert!(buf.iter().all(|e| matches!(e, SourceEvent::Disconnected(_))));
    assert!(!buf.is_empty());
}

#[test]
fn official_python_client_works_against_the_simulator() {
    let sim = Sim::start(0);
    let script = repo_root().join("tests/python/official_client.py");
    let out = std::process::Command::new("python3").arg(&script).arg(sim.port.to_string()).output().expect("python3");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "client failed:\n{stdout}\n{}", String::from_utf8_lossy(&out.stderr));
    let result: serde_json::Value = serde_json::from_str(stdout.lines().last().unwrap_or("")).expect("JSON result");
    assert_eq!(result["version"], "3.5.1");
    assert!(result["sub_port"].as_u64().unwrap() > 0);
    assert_eq!(result["fixation_topic"], "fixations");
    assert!(result["fixation_id"].as_u64().is_some());
    assert_eq!(result["frame_topic"], "frame.world");
    assert_eq!(result["frame_size"], serde_json::json!([W, H]));
    assert_eq!(result["gray_bytes"], (W * H) as u64);
    assert_eq!(result["started_format"], "gray");
}
