//! A Pupil Capture stand-in that is exact on the wire: Pupil Remote's command
//! table, the XSUB/XPUB backbone on random ports, frame publishing in all four
//! formats, and fixations emitted like the online detector (same id re-sent
//! every world frame while dwelling, duration ≈ min_duration, timestamp =
//! window start). Driven by a world-frame source and a scripted gaze path.

use crate::SimError;
use std::collections::VecDeque;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::SyncSender;
use std::time::{Duration, Instant};

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};
use serde::Deserialize;

use crate::scene::frame_clock::FrameClock;
pub use crate::scene::spec::{default_bias, default_confidence, default_jitter};
use crate::scene::truth::FrameTruth;
use eyerac::pupil::frames::{self, FrameFormat};
use eyerac::pupil::{BusMessage, FixationDatum, FrameHeader, GazeDatum, Notification, decode, encode_named};

/// A loopback port no one listens on, drawn at random from below the OS's
/// ephemeral range: a port the OS hands out (for a bind to port 0 or an
/// outgoing connection, e.g. a dora daemon's) can be taken again in the
/// instant between its release here and the simulator's bind; one below
/// that range is only ever taken by a bind to it by number.
pub fn free_loopback_port() -> Result<u16, SimError> {
    use rand::Rng;
    let ephemeral_from = std::fs::read_to_string("/proc/sys/net/ipv4/ip_local_port_range").ok().and_then(|s| s.split_whitespace().next().and_then(|p| p.parse::<u16>().ok())).unwrap_or(32768);
    // Above the well-known and most registered services' ports.
    const LOWEST: u16 = 20000;
    let mut rng = rand::rng();
    for _ in 0..200 {
        let port = if ephemeral_from > LOWEST + 1000 { rng.random_range(LOWEST..ephemeral_from) } else { rng.random_range(1024..ephemeral_from.max(1025)) };
        if std::net::TcpListener::bind(("127.0.0.1", port)).is_ok() {
            return Ok(port);
        }
    }
    Err(SimError::invalid("a free loopback port", format!("none below {ephemeral_from} after 200 tries")))
}

/// Points the simulated Capture of a dataflow (the `pupil-capture-sim`
/// node's `--port`) and the Pupil source reading it (`PUPIL_PORT`) at a
/// free loopback port, so that a run never waits on, or fails at, a port
/// the last run's Capture still holds. Returns the port; an error where
/// the dataflow has no simulated Capture or no free port is found.
pub fn use_free_capture_port(dataflow: &mut serde_yaml::Value) -> Result<u16, SimError> {
    let port = free_loopback_port()?;
    let bad = |why: &str| SimError::invalid("the dataflow", why);
    let nodes = dataflow["nodes"].as_sequence_mut().ok_or_else(|| bad("has no nodes"))?;
    if !nodes.iter().any(|n| n["id"].as_str() == Some("pupil-capture-sim")) {
        return Err(bad("has no pupil-capture-sim node"));
    }
    for node in nodes.iter_mut() {
        match node["id"].as_str() {
            Some("pupil-capture-sim") => {
                let args = node["args"].as_str().ok_or_else(|| bad("pupil-capture-sim has no args"))?;
                let mut words: Vec<String> = args.split_whitespace().map(str::to_string).collect();
                let at = words.iter().position(|w| w == "--port").ok_or_else(|| bad("pupil-capture-sim's args have no --port"))?;
                *words.get_mut(at + 1).ok_or_else(|| bad("pupil-capture-sim's --port has no value"))? = port.to_string();
                node["args"] = words.join(" ").into();
            }
            Some("pupil-source") if node["env"]["PUPIL_PORT"].is_string() => node["env"]["PUPIL_PORT"] = port.to_string().into(),
            _ => {}
        }
    }
    Ok(port)
}

/// How long a taken Pupil Remote port is waited for.
const PORT_WAIT: Duration = Duration::from_secs(10);

/// What `v` answers.
pub const PUPIL_VERSION: &str = "3.5.1";

/// The Pupil Remote command table, in Pupil Capture's order. Returns the reply
/// (`None`: Pupil sends none) and the effect for the caller to apply.
#[derive(Debug, Clone, PartialEq)]
pub enum RemoteEffect {
    None,
    Forward(Vec<Vec<u8>>),
    StartRecording(String),
    StopRecording,
    Calibration(bool),
    SetTime(f64),
}

pub fn remote_reply(frames: &[Vec<u8>], sub_port: u16, pub_port: u16, pupil_now: f64) -> (Option<String>, RemoteEffect) {
    if frames.len() > 1 {
        return (Some("Message forwarded.".into()), RemoteEffect::Forward(frames.to_vec()));
    }
    let msg = frames.first().map(|f| String::from_utf8_lossy(f).into_owned()).unwrap_or_default();
    if msg.is_empty() {
        return (None, RemoteEffect::None);
    }
    let ok = || Some("OK".to_string());
    if msg == "SUB_PORT" {
        (Some(sub_port.to_string()), RemoteEffect::None)
    } else if msg == "PUB_PORT" {
        (Some(pub_port.to_string()), RemoteEffect::None)
    } else if msg.starts_with('R') {
        (ok(), RemoteEffect::StartRecording(msg.get(2..).unwrap_or("").trim().to_string()))
    } else if msg.starts_with('r') {
        (ok(), RemoteEffect::StopRecording)
    } else if msg == "C" || msg == "c" {
        (ok(), RemoteEffect::Calibration(msg == "C"))
    } else if msg.starts_with('T') {
        let arg = msg.get(2..).unwrap_or("");
        match arg.trim().parse::<f64>() {
            Ok(v) => (Some("Timesync successful.".into()), RemoteEffect::SetTime(v)),
            Err(_) => (Some(format!("'{arg}' cannot be converted to float.")), RemoteEffect::None),
        }
    } else if msg.starts_with('t') {
        (Some(python_float_repr(pupil_now)), RemoteEffect::None)
    } else if msg.starts_with('v') {
        (Some(PUPIL_VERSION.into()), RemoteEffect::None)
    } else {
        (Some("Unknown command.".into()), RemoteEffect::None)
    }
}

/// Python's `repr(float)`: shortest round-trip digits, always with a point.
pub fn python_float_repr(v: f64) -> String {
    let s = format!("{v}");
    if s.contains(['.', 'e', 'i', 'N']) { s } else { format!("{s}.0") }
}

/// The world camera's pinhole model, for turning gaze into visual angles.
#[derive(Debug, Clone, Copy, Deserialize)]
pub struct WorldCamera {
    pub width: u32,
    pub height: u32,
    pub fx: f64,
    pub fy: f64,
}

impl Default for WorldCamera {
    /// Pupil Core's 1280×720 world camera (the scene simulator's rig).
    fn default() -> Self {
        Self::from_intrinsics(&crate::scene::rig::pupil_core_world())
    }
}

impl WorldCamera {
    pub fn from_intrinsics(k: &eyerac::schema::Intrinsics) -> Self {
        Self { width: k.width, height: k.height, fx: k.fx, fy: k.fy }
    }

    fn ray(&self, norm: [f64; 2]) -> [f64; 3] {
        let px = (norm[0] - 0.5) * self.width as f64 / self.fx;
        let py = (0.5 - norm[1]) * self.height as f64 / self.fy;
        let n = (px * px + py * py + 1.0).sqrt();
        [px / n, py / n, 1.0 / n]
    }
    /// Angle between two gaze points, degrees.
    pub fn angle_deg(&self, a: [f64; 2], b: [f64; 2]) -> f64 {
        let (ra, rb) = (self.ray(a), self.ray(b));
        let dot = (ra[0] * rb[0] + ra[1] * rb[1] + ra[2] * rb[2]).clamp(-1.0, 1.0);
        dot.acos().to_degrees()
    }
    /// Normalized offset of `deg` degrees, horizontally and vertically.
    fn deg_to_norm(&self, deg: f64) -> [f64; 2] {
        let t = deg.to_radians().tan();
        [t * self.fx / self.width as f64, t * self.fy / self.height as f64]
    }
}

/// One segment of a scripted gaze path: look at a point for a while.
#[derive(Debug, Clone, Deserialize, PartialEq)]
pub struct GazeSegment {
    /// Normalized target, origin bottom-left (may be off-image).
    pub x: f64,
    pub y: f64,
    pub hold_s: f64,
}

/// A scripted gaze path (YAML): segments in order, optionally looped.
#[derive(Debug, Clone, Deserialize, PartialEq)]
pub struct GazeScript {
    pub segments: Vec<GazeSegment>,
    #[serde(default = "yes")]
    pub looped: bool,
    /// Per-sample jitter (tracker precision), degrees.
    #[serde(default = "default_jitter")]
    pub jitter_deg: f64,
    /// Per-segment offset (tracker accuracy), degrees.
    #[serde(default = "default_bias")]
    pub bias_deg: f64,
    #[serde(default = "default_confidence")]
    pub confidence: f64,
}

fn yes() -> bool {
    true
}

impl GazeScript {
    pub fn load(path: &Path) -> Result<Self, SimError> {
        let text = std::fs::read_to_string(path).map_err(SimError::io(path))?;
        let script: Self = serde_yaml::from_str(&text).map_err(SimError::yaml(path))?;
        script.validate().map_err(|e| e.of(path.display()))?;
        Ok(script)
    }

    pub fn validate(&self) -> Result<(), SimError> {
        if self.segments.is_empty() {
            return Err(SimError::invalid("the gaze script", "has no segments"));
        }
        for (i, s) in self.segments.iter().enumerate() {
            if !(s.hold_s.is_finite() && s.hold_s > 0.0 && s.x.is_finite() && s.y.is_finite()) {
                return Err(SimError::invalid(format!("gaze script segment {i}"), "needs finite x, y and hold_s > 0"));
            }
        }
        Ok(())
    }

    /// A gaze that rests on the image centre.
    pub fn centre() -> Self {
        Self { segments: vec![GazeSegment { x: 0.5, y: 0.5, hold_s: 1.0 }], looped: true, jitter_deg: default_jitter(), bias_deg: default_bias(), confidence: default_confidence() }
    }

    fn period(&self) -> f64 {
        self.segments.iter().map(|s| s.hold_s).sum()
    }

    /// Segment index active at `t` seconds into the script (None: script over).
    pub fn segment_at(&self, t: f64) -> Option<usize> {
        let period = self.period();
        let mut t = if self.looped { t.rem_euclid(period) } else { t };
        for (i, s) in self.segments.iter().enumerate() {
            if t < s.hold_s {
                return Some(i);
            }
            t -= s.hold_s;
        }
        None
    }

    /// Number of whole segments started by `t` (counts loops), so each
    /// visit of a segment gets its own accuracy offset.
    fn visit_at(&self, t: f64) -> u64 {
        let period = self.period();
        let loops = if self.looped { (t / period).floor().max(0.0) } else { 0.0 };
        loops as u64 * self.segments.len() as u64 + self.segment_at(t).unwrap_or(self.segments.len()) as u64
    }
}

/// Deterministic gaze samples along a script.
pub struct GazeGenerator {
    script: GazeScript,
    camera: WorldCamera,
    seed: u64,
    rng: ChaCha8Rng,
    visit: Option<(u64, [f64; 2])>,
}

impl GazeGenerator {
    pub fn new(script: GazeScript, camera: WorldCamera, seed: u64) -> Self {
        Self { script, camera, seed, rng: ChaCha8Rng::seed_from_u64(seed), visit: None }
    }

    /// Gaze at `t` seconds into the script: (norm_pos, confidence), or None
    /// when a non-looping script is over (eyes closed / no gaze).
    pub fn sample(&mut self, t: f64) -> Option<([f64; 2], f64)> {
        let seg = &self.script.segments[self.script.segment_at(t)?];
        let visit = self.script.visit_at(t);
        let bias = match self.visit {
            Some((v, b)) if v == visit => b,
            _ => {
                // Accuracy offset: fixed per visit, from its own seeded stream.
                let mut r = ChaCha8Rng::seed_from_u64(self.seed ^ visit.wrapping_mul(0x9E37_79B9_7F4A_7C15));
                let angle = Normal::new(0.0, std::f64::consts::PI).expect("finite").sample(&mut r);
                let d = self.camera.deg_to_norm(self.script.bias_deg);
                let b = [d[0] * angle.cos(), d[1] * angle.sin()];
                self.visit = Some((visit, b));
                b
            }
        };
        let jitter = self.camera.deg_to_norm(self.script.jitter_deg);
        let n = Normal::new(0.0, 1.0).expect("finite");
        let pos = [seg.x + bias[0] + jitter[0] * n.sample(&mut self.rng), seg.y + bias[1] + jitter[1] * n.sample(&mut self.rng)];
        // Pupil clamps norm_pos to ±100.
        Some(([pos[0].clamp(-100.0, 100.0), pos[1].clamp(-100.0, 100.0)], self.script.confidence))
    }
}

/// Parameters of Pupil's online fixation detector.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FixationParams {
    pub max_dispersion_deg: f64,
    pub min_duration_s: f64,
}

impl Default for FixationParams {
    fn default() -> Self {
        Self { max_dispersion_deg: 3.0, min_duration_s: 0.3 }
    }
}

/// Emulates the online detector's output stream.
pub struct OnlineFixationDetector {
    pub params: FixationParams,
    camera: WorldCamera,
    gaze: VecDeque<(f64, [f64; 2], f64)>,
    current: Option<(u64, [f64; 2])>,
    next_id: u64,
}

impl OnlineFixationDetector {
    pub fn new(params: FixationParams, camera: WorldCamera) -> Self {
        Self { params, camera, gaze: VecDeque::new(), current: None, next_id: 1 }
    }

    pub fn push_gaze(&mut self, t: f64, pos: [f64; 2], confidence: f64) {
        self.gaze.push_back((t, pos, confidence));
    }

    /// Called once per world frame: the fixation datum to publish, if any.
    pub fn on_world_frame(&mut self, now: f64) -> Option<FixationDatum> {
        let start = now - self.params.min_duration_s;
        while self.gaze.front().is_some_and(|g| g.0 < start) {
            self.gaze.pop_front();
        }
        let window: Vec<_> = self.gaze.iter().filter(|g| g.2 > 0.6).collect();
        let (first, last) = (window.first()?, window.last()?);
        let span = last.0 - first.0;
        // Need (almost) the whole window covered by confident gaze.
        if window.len() < 3 || span < 0.8 * self.params.min_duration_s {
            self.current = None;
            return None;
        }
        let mut dispersion: f64 = 0.0;
        for (i, a) in window.iter().enumerate() {
            for b in &window[i + 1..] {
                dispersion = dispersion.max(self.camera.angle_deg(a.1, b.1));
            }
        }
        if dispersion > self.params.max_dispersion_deg {
            self.current = None;
            return None;
        }
        let n = window.len() as f64;
        let mean = [window.iter().map(|g| g.1[0]).sum::<f64>() / n, window.iter().map(|g| g.1[1]).sum::<f64>() / n];
        let id = match self.current {
            Some((id, m)) if self.camera.angle_deg(m, mean) <= self.params.max_dispersion_deg => id,
            _ => {
                self.next_id += 1;
                self.next_id - 1
            }
        };
        self.current = Some((id, mean));
        Some(FixationDatum {
            topic: "fixations".into(),
            norm_pos: mean,
            dispersion,
            method: "2d gaze".into(),
            base_data: window.iter().map(|g| ("gaze.2d.01.".to_string(), g.0)).collect(),
            timestamp: first.0,
            duration: span * 1000.0,
            confidence: window.iter().map(|g| g.2).sum::<f64>() / n,
            id,
            gaze_point_3d: None,
        })
    }
}

/// Where the simulated world camera's frames come from.
pub enum WorldFrames {
    /// The built-in test pattern (see [`pattern_pixel`]).
    Pattern { width: u32, height: u32 },
    /// One image, every frame.
    Still { width: u32, height: u32, bgr: Vec<u8> },
    /// Images of a folder in name order, looped.
    Folder { paths: Vec<PathBuf> },
}

/// The test pattern's pixel (B, G, R): gradients in x and y, frame index in R.
pub fn pattern_pixel(x: u32, y: u32, width: u32, height: u32, index: u64) -> [u8; 3] {
    [(x as u64 * 255 / width.saturating_sub(1).max(1) as u64) as u8, (y as u64 * 255 / height.saturating_sub(1).max(1) as u64) as u8, ((index * 8) % 256) as u8]
}

fn read_bgr(path: &Path) -> Result<(u32, u32, Vec<u8>), SimError> {
    use opencv::prelude::*;
    let name = path.to_str().ok_or_else(|| SimError::invalid(path.display(), "not UTF-8"))?;
    let m = opencv::imgcodecs::imread(name, opencv::imgcodecs::IMREAD_COLOR)?;
    if m.empty() {
        return Err(SimError::invalid(path.display(), "cannot read image"));
    }
    let data = m.data_bytes()?.to_vec();
    Ok((m.cols() as u32, m.rows() as u32, data))
}

impl WorldFrames {
    pub fn from_path(path: &Path) -> Result<Self, SimError> {
        if path.is_dir() {
            let mut paths: Vec<PathBuf> = std::fs::read_dir(path)
                .map_err(SimError::io(path))?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().and_then(|e| e.to_str()).is_some_and(|e| matches!(e.to_ascii_lowercase().as_str(), "png" | "jpg" | "jpeg")))
                .collect();
            paths.sort();
            if paths.is_empty() {
                return Err(SimError::invalid(path.display(), "no png/jpg frames"));
            }
            Ok(Self::Folder { paths })
        } else {
            let (width, height, bgr) = read_bgr(path)?;
            Ok(Self::Still { width, height, bgr })
        }
    }

    /// BGR pixels of frame `index`.
    pub fn frame(&self, index: u64) -> Result<(u32, u32, Vec<u8>), SimError> {
        match self {
            Self::Pattern { width, height } => {
                let (w, h) = (*width, *height);
                let mut out = Vec::with_capacity(w as usize * h as usize * 3);
                for y in 0..h {
                    for x in 0..w {
                        out.extend_from_slice(&pattern_pixel(x, y, w, h, index));
                    }
                }
                Ok((w, h, out))
            }
            Self::Still { width, height, bgr } => Ok((*width, *height, bgr.clone())),
            Self::Folder { paths } => read_bgr(&paths[(index % paths.len() as u64) as usize]),
        }
    }
}

/// What the simulated world camera and the eyes see: the frames Capture
/// publishes and the gaze its detectors are fed.
pub trait WorldFeed: Send {
    /// BGR frame `index`, captured `t` seconds into the run.
    fn frame(&mut self, index: u64, t: f64) -> Result<(u32, u32, Vec<u8>), SimError>;
    /// The same frame with its ground truth, where the feed has one (a
    /// simulated scene); the default has none.
    fn frame_with_truth(&mut self, index: u64, t: f64) -> Result<(u32, u32, Vec<u8>, Option<FrameTruth>), SimError> {
        self.frame(index, t).map(|(w, h, bgr)| (w, h, bgr, None))
    }
    /// Gaze sample `sample` at `t`: (norm_pos, confidence), None: no gaze.
    fn gaze(&mut self, t: f64, sample: u64) -> Option<([f64; 2], f64)>;
    /// Every frame is the same image (encode it once).
    fn still(&self) -> bool {
        false
    }
    fn camera(&self) -> WorldCamera;
}

/// Frames from a pattern, image or folder; gaze from a YAML script.
pub struct ScriptedWorld {
    pub frames: WorldFrames,
    gaze: GazeGenerator,
    camera: WorldCamera,
}

impl ScriptedWorld {
    pub fn new(frames: WorldFrames, script: GazeScript, camera: WorldCamera, seed: u64) -> Self {
        Self { frames, gaze: GazeGenerator::new(script, camera, seed), camera }
    }
}

impl WorldFeed for ScriptedWorld {
    fn frame(&mut self, index: u64, _t: f64) -> Result<(u32, u32, Vec<u8>), SimError> {
        self.frames.frame(index)
    }
    fn gaze(&mut self, t: f64, _sample: u64) -> Option<([f64; 2], f64)> {
        self.gaze.sample(t)
    }
    fn still(&self) -> bool {
        matches!(self.frames, WorldFrames::Still { .. })
    }
    fn camera(&self) -> WorldCamera {
        self.camera
    }
}

pub struct SimConfig {
    pub host: String,
    /// Pupil Remote port; 0 picks a free one (see [`SimServer::remote_port`]).
    pub remote_port: u16,
    pub fps: f64,
    pub world: Box<dyn WorldFeed>,
    pub fixation: FixationParams,
    pub gaze_hz: f64,
    pub publish_gaze: bool,
    pub jpeg_quality: i32,
    /// Stop after this many world frames (None: run until stopped).
    pub max_frames: Option<u64>,
    /// Where each published frame's ground truth goes, when the world has
    /// one (the simulated detector's input). Never blocks the frame loop:
    /// a full channel drops the truth and counts it.
    pub truth: Option<SyncSender<WorldTruth>>,
}

/// Ground truth of one published world frame: its Pupil frame index and
/// timestamp, as the frame's header carries them.
#[derive(Debug, Clone)]
pub struct WorldTruth {
    pub index: u64,
    pub timestamp: f64,
    pub truth: FrameTruth,
}

impl Default for SimConfig {
    fn default() -> Self {
        Self {
            host: "127.0.0.1".into(),
            remote_port: 50020,
            fps: 30.0,
            world: Box::new(ScriptedWorld::new(WorldFrames::Pattern { width: 1280, height: 720 }, GazeScript::centre(), WorldCamera::default(), 1)),
            fixation: FixationParams::default(),
            gaze_hz: 120.0,
            publish_gaze: false,
            jpeg_quality: 90,
            max_frames: None,
            truth: None,
        }
    }
}

/// Counters the simulator reports when it stops.
#[derive(Debug, Default, Clone, PartialEq)]
pub struct SimStats {
    pub frames: u64,
    pub fixations: u64,
    pub gaze: u64,
    pub remote_requests: u64,
    pub notifications: u64,
    /// Frame truths left out because their consumer was behind.
    pub truth_dropped: u64,
    /// World frames never sent because the simulator was behind their time
    /// (`FrameClock`): the frame index skips them.
    pub frames_dropped: u64,
    /// Sum over the world frames sent of the time from their capture stamp
    /// to their sending (rendering and encoding): what a frame's age owes to
    /// the simulator, not to the chain that carries it.
    pub send_delay_ms_total: u64,
}

/// A running simulator: bound sockets and the backbone proxy thread.
pub struct SimServer {
    ctx: zmq::Context,
    cfg: SimConfig,
    rep: zmq::Socket,
    publisher: zmq::Socket,
    notify_sub: zmq::Socket,
    proxy_control: zmq::Socket,
    proxy: Option<std::thread::JoinHandle<()>>,
    remote_port: u16,
    sub_port: u16,
    pub_port: u16,
    epoch: Instant,
    /// Pupil time = seconds since `epoch` + `time_base`.
    time_base: f64,
    format: FrameFormat,
    stats: SimStats,
}

fn bound_port(s: &zmq::Socket) -> Result<u16, SimError> {
    let ep = s.get_last_endpoint()?.map_err(|_| SimError::invalid("a bound endpoint", "not UTF-8"))?;
    ep.rsplit(':').next().and_then(|p| p.parse().ok()).ok_or_else(|| SimError::invalid(&ep, "no port in it"))
}

/// Subject of the notification [`wait_for_bus`] sends itself.
const BUS_PROBE: &str = "eyerac_sim.bus_ready";

/// Publishes a probe notification until its own subscriber gets it. A
/// subscription reaches the publisher through the proxy some time after
/// connecting (ZeroMQ's slow joiner); a client's first request — the Pupil
/// source's `frame_publishing.set_format` — sent before that was lost, and
/// the sim published its default format for good (seen under CI load).
fn wait_for_bus(publisher: &zmq::Socket, sub: &zmq::Socket) -> Result<(), SimError> {
    let [topic, payload] = Notification::new(BUS_PROBE).to_frames();
    let deadline = Instant::now() + Duration::from_secs(10);
    while Instant::now() < deadline {
        let _ = publisher.send_multipart([&topic[..], &payload[..]], zmq::DONTWAIT);
        if sub.poll(zmq::POLLIN, 20)? > 0 {
            // Drain the probes: they are not the client's notifications.
            while sub.recv_multipart(zmq::DONTWAIT).is_ok() {}
            return Ok(());
        }
    }
    Err(SimError::invalid("the sim's notification bus", "did not connect within 10 s"))
}

impl SimServer {
    pub fn bind(cfg: SimConfig) -> Result<Self, SimError> {
        let ctx = zmq::Context::new();
        let xsub = ctx.socket(zmq::XSUB)?;
        let xpub = ctx.socket(zmq::XPUB)?;
        // A slow subscriber must not make the backbone buffer gigabytes of frames.
        xpub.set_sndhwm(64)?;
        xsub.bind(&format!("tcp://{}:*", cfg.host))?;
        xpub.bind(&format!("tcp://{}:*", cfg.host))?;
        let (pub_port, sub_port) = (bound_port(&xsub)?, bound_port(&xpub)?);
        let control_ep = format!("inproc://proxy-control-{}", std::process::id());
        let proxy_control = ctx.socket(zmq::PAIR)?;
        proxy_control.bind(&control_ep)?;
        let ctx2 = ctx.clone();
        let (mut xsub, mut xpub) = (xsub, xpub);
        let proxy = std::thread::spawn(move || {
            let Ok(mut control) = ctx2.socket(zmq::PAIR) else { return };
            if control.connect(&control_ep).is_ok() {
                let _ = zmq::proxy_steerable(&mut xsub, &mut xpub, &mut control);
            }
        });
        let rep = Self::bind_rep(&ctx, &cfg.host, cfg.remote_port)?;
        let remote_port = bound_port(&rep)?;
        let publisher = ctx.socket(zmq::PUB)?;
        publisher.set_sndhwm(64)?;
        publisher.connect(&format!("tcp://{}:{pub_port}", cfg.host))?;
        let notify_sub = ctx.socket(zmq::SUB)?;
        notify_sub.connect(&format!("tcp://{}:{sub_port}", cfg.host))?;
        notify_sub.set_subscribe(b"notify.")?;
        wait_for_bus(&publisher, &notify_sub)?;
        Ok(Self {
            ctx,
            cfg,
            rep,
            publisher,
            notify_sub,
            proxy_control,
            proxy: Some(proxy),
            remote_port,
            sub_port,
            pub_port,
            epoch: Instant::now(),
            time_base: 1000.0,
            format: FrameFormat::Jpeg, // Pupil's default since v2.1
            stats: SimStats::default(),
        })
    }

    fn bind_rep(ctx: &zmq::Context, host: &str, port: u16) -> Result<zmq::Socket, SimError> {
        Self::bind_rep_waiting(ctx, host, port, PORT_WAIT)
    }

    /// Binds Pupil Remote; a port still held (the last run's simulator
    /// on its way out) is waited for up to `wait`, said once, rather than
    /// failing at once and being restarted by the dataflow again and again.
    fn bind_rep_waiting(ctx: &zmq::Context, host: &str, port: u16, wait: Duration) -> Result<zmq::Socket, SimError> {
        let rep = ctx.socket(zmq::REP)?;
        rep.set_linger(0)?;
        let ep = if port == 0 { format!("tcp://{host}:*") } else { format!("tcp://{host}:{port}") };
        let since = Instant::now();
        let mut said = false;
        loop {
            match rep.bind(&ep) {
                Ok(()) => return Ok(rep),
                Err(zmq::Error::EADDRINUSE) if since.elapsed() < wait => {
                    if !said {
                        eprintln!("pupil-capture-sim: {ep} is taken (the last run's simulator?); waiting up to {:.0} s", wait.as_secs_f64());
                        said = true;
                    }
                    std::thread::sleep(Duration::from_millis(100));
                }
                Err(e) => return Err(SimError::invalid(format!("bind Pupil Remote on {ep}"), e)),
            }
        }
    }

    pub fn remote_port(&self) -> u16 {
        self.remote_port
    }
    pub fn sub_port(&self) -> u16 {
        self.sub_port
    }
    pub fn pub_port(&self) -> u16 {
        self.pub_port
    }
    pub fn stats(&self) -> &SimStats {
        &self.stats
    }

    pub fn pupil_now(&self) -> f64 {
        self.epoch.elapsed().as_secs_f64() + self.time_base
    }

    fn publish(&self, frames: &[&[u8]]) {
        // PUB never blocks; a full queue drops, as on the real bus.
        let _ = self.publisher.send_multipart(frames.iter().copied(), zmq::DONTWAIT);
    }

    fn notify(&self, n: &Notification) {
        let [topic, payload] = n.to_frames();
        self.publish(&[&topic, &payload]);
    }

    fn handle_remote(&mut self) -> Result<(), SimError> {
        let frames = match self.rep.recv_multipart(zmq::DONTWAIT) {
            Ok(f) => f,
            Err(zmq::Error::EAGAIN) => return Ok(()),
            Err(e) => return Err(e.into()),
        };
        self.stats.remote_requests += 1;
        let (reply, effect) = remote_reply(&frames, self.sub_port, self.pub_port, self.pupil_now());
        match effect {
            RemoteEffect::Forward(f) => {
                let refs: Vec<&[u8]> = f.iter().map(Vec::as_slice).collect();
                self.publish(&refs);
            }
            RemoteEffect::SetTime(v) => {
                self.time_base = v - self.epoch.elapsed().as_secs_f64();
            }
            RemoteEffect::StartRecording(_) | RemoteEffect::StopRecording | RemoteEffect::Calibration(_) | RemoteEffect::None => {}
        }
        match reply {
            Some(r) => Ok(self.rep.send(r.as_bytes(), 0)?),
            None => {
                // Pupil raises and never answers; REP lockstep needs a fresh socket.
                self.rep = Self::bind_rep(&self.ctx, &self.cfg.host, self.remote_port)?;
                Ok(())
            }
        }
    }

    fn handle_notifications(&mut self) {
        while let Ok(frames) = self.notify_sub.recv_multipart(zmq::DONTWAIT) {
            let Ok(BusMessage::Notification(n)) = decode(&frames) else { continue };
            if n.subject == BUS_PROBE {
                continue; // a late copy of bind's own probe
            }
            self.stats.notifications += 1;
            match n.subject.as_str() {
                "frame_publishing.set_format" => {
                    if let Some(f) = n.get("format").and_then(|v| v.as_str()).and_then(FrameFormat::parse) {
                        self.format = f;
                        self.notify(&Notification::new("frame_publishing.started").with("format", f.as_str()));
                    }
                }
                "start_plugin" if n.get("name").and_then(|v| v.as_str()) == Some("Fixation_Detector") => {
                    if let Some(rmpv::Value::Map(args)) = n.get("args") {
                        for (k, v) in args {
                            match (k.as_str(), v.as_f64().or_else(|| v.as_i64().map(|i| i as f64))) {
                                (Some("max_dispersion"), Some(d)) if d > 0.0 => self.cfg.fixation.max_dispersion_deg = d,
                                (Some("min_duration"), Some(ms)) if ms > 0.0 => self.cfg.fixation.min_duration_s = ms / 1000.0,
                                _ => {}
                            }
                        }
                    }
                }
                _ => {}
            }
        }
    }

    /// Serves until `stop` is set (or `max_frames` world frames were sent).
    /// World frames follow a `FrameClock`: frame `i` is taken within
    /// `[i / fps, (i + 1) / fps)`; frames whose slot passed while it was
    /// behind are dropped.
    pub fn run(&mut self, stop: &AtomicBool) -> Result<SimStats, SimError> {
        let mut detector = OnlineFixationDetector::new(self.cfg.fixation, self.cfg.world.camera());
        let mut gaze_k: u64 = 0;
        let mut clock = FrameClock::new(self.cfg.fps)?;
        let gaze_period = 1.0 / self.cfg.gaze_hz.max(1.0);
        let start = Instant::now();
        let mut gaze_t = 0.0; // script time of the next gaze sample
        let mut encoded: Option<(FrameFormat, u32, u32, Arc<Vec<u8>>)> = None;
        while !stop.load(Ordering::Relaxed) && self.cfg.max_frames.is_none_or(|m| self.stats.frames < m) {
            let next_frame = start + Duration::from_secs_f64(clock.next_due_s());
            let wait = next_frame.saturating_duration_since(Instant::now());
            let mut items = [self.rep.as_poll_item(zmq::POLLIN), self.notify_sub.as_poll_item(zmq::POLLIN)];
            zmq::poll(&mut items, (wait.as_millis() as i64).clamp(0, 50))?;
            let (remote_ready, notify_ready) = (items[0].is_readable(), items[1].is_readable());
            if remote_ready {
                self.handle_remote()?;
            }
            if notify_ready {
                self.handle_notifications();
            }
            let script_now = start.elapsed().as_secs_f64();
            let Some(tick) = clock.take(script_now) else { continue };
            self.stats.frames_dropped += tick.dropped;
            let index = tick.index;
            let pupil_offset = self.pupil_now() - script_now;
            while gaze_t <= script_now {
                gaze_k += 1;
                if let Some((pos, conf)) = self.cfg.world.gaze(gaze_t, gaze_k) {
                    let ts = gaze_t + pupil_offset;
                    detector.push_gaze(ts, pos, conf);
                    if self.cfg.publish_gaze {
                        let g = GazeDatum { topic: "gaze.2d.01.".into(), norm_pos: pos, confidence: conf, timestamp: ts };
                        self.publish(&[b"gaze.2d.01.", &encode_named(&g)]);
                        self.stats.gaze += 1;
                    }
                }
                gaze_t += gaze_period;
            }
            let now = self.pupil_now();
            if let Some(f) = detector.on_world_frame(now) {
                self.publish(&[b"fixations", &encode_named(&f)]);
                self.stats.fixations += 1;
            }
            // A still image is encoded once per format, not every frame.
            let reuse = self.cfg.world.still() && encoded.as_ref().is_some_and(|e| e.0 == self.format);
            // Stamped with the instant the frame shows (capture time, as
            // Capture does), taken before rendering and encoding.
            let captured = script_now + pupil_offset;
            let mut truth = None;
            if !reuse {
                let (w, h, bgr) = if self.cfg.truth.is_some() {
                    let (w, h, bgr, t) = self.cfg.world.frame_with_truth(index, script_now)?;
                    truth = t;
                    (w, h, bgr)
                } else {
                    self.cfg.world.frame(index, script_now)?
                };
                let blob = frames::encode(self.format, w, h, &bgr, self.cfg.jpeg_quality)?;
                encoded = Some((self.format, w, h, Arc::new(blob)));
            }
            let (fmt, w, h, blob) = encoded.as_ref().expect("set above");
            let header = FrameHeader { topic: "frame.world".into(), width: *w, height: *h, index, timestamp: captured, format: fmt.as_str().into() };
            self.publish(&[b"frame.world", &encode_named(&header), blob]);
            self.stats.frames += 1;
            self.stats.send_delay_ms_total += ((self.pupil_now() - captured).max(0.0) * 1e3).round() as u64;
            if let (Some(tx), Some(truth)) = (&self.cfg.truth, truth)
                && tx.try_send(WorldTruth { index, timestamp: captured, truth }).is_err()
            {
                self.stats.truth_dropped += 1;
            }
        }
        Ok(self.stats.clone())
    }
}

impl Drop for SimServer {
    fn drop(&mut self) {
        let _ = self.proxy_control.send("TERMINATE", 0);
        if let Some(p) = self.proxy.take() {
            let _ = p.join();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn f(s: &str) -> Vec<Vec<u8>> {
        vec![s.as_bytes().to_vec()]
    }

    #[test]
    fn a_free_loopback_port_is_bindable_and_never_one_the_os_hands_to_connections() {
        let ephemeral_from: u16 = std::fs::read_to_string("/proc/sys/net/ipv4/ip_local_port_range").unwrap().split_whitespace().next().unwrap().parse().unwrap();
        for _ in 0..50 {
            let port = free_loopback_port().unwrap();
            assert!(port < ephemeral_from, "{port} is in the ephemeral range from {ephemeral_from}");
            assert!(std::net::TcpListener::bind(("127.0.0.1", port)).is_ok(), "{port} not bindable");
        }
    }

    #[test]
    fn a_taken_remote_port_is_waited_for_then_bound_and_one_never_freed_is_an_error() {
        let ctx = zmq::Context::new();
        let holder = ctx.socket(zmq::REP).unwrap();
        holder.set_linger(0).unwrap();
        holder.bind("tcp://127.0.0.1:*").unwrap();
        let ep = holder.get_last_endpoint().unwrap().unwrap();
        let port: u16 = ep.rsplit(':').next().unwrap().parse().unwrap();
        // Never freed: an error naming the endpoint once the wait is over.
        let Err(e) = SimServer::bind_rep_waiting(&ctx, "127.0.0.1", port, Duration::from_millis(300)) else { panic!("bound a port still held") };
        assert!(e.to_string().contains(&port.to_string()), "{e}");
        // Freed 0.4 s later: bound.
        let release = std::thread::spawn(move || {
            std::thread::sleep(Duration::from_millis(400));
            drop(holder);
        });
        let started = Instant::now();
        let rep = SimServer::bind_rep_waiting(&ctx, "127.0.0.1", port, Duration::from_secs(5));
        release.join().unwrap();
        assert!(rep.is_ok(), "{:?}", rep.err());
        assert!(started.elapsed() >= Duration::from_millis(300));
    }

    #[test]
    fn a_dataflow_given_a_free_capture_port_has_its_simulator_and_source_agree_on_it() {
        let mut yaml: serde_yaml::Value = serde_yaml::from_str(
            "nodes:\n  - { id: pupil-capture-sim, args: --host 127.0.0.1 --port 50120 --fps 10 }\n  - { id: pupil-source, env: { PUPIL_HOST: 127.0.0.1, PUPIL_PORT: '50120' } }\n",
        )
        .unwrap();
        let port = use_free_capture_port(&mut yaml).unwrap();
        assert_ne!(port, 0);
        assert_eq!(yaml["nodes"][0]["args"].as_str().unwrap(), format!("--host 127.0.0.1 --port {port} --fps 10"));
        assert_eq!(yaml["nodes"][1]["env"]["PUPIL_PORT"].as_str().unwrap(), port.to_string());
        let mut no_sim: serde_yaml::Value = serde_yaml::from_str("nodes:\n  - { id: pupil-source, env: { PUPIL_PORT: '50020' } }\n").unwrap();
        assert!(use_free_capture_port(&mut no_sim).is_err());
        assert_eq!(no_sim["nodes"][0]["env"]["PUPIL_PORT"].as_str(), Some("50020"), "a real Capture's port is left alone");
    }

    #[test]
    fn remote_table_matches_pupil_capture() {
        let r = |s: &str| remote_reply(&f(s), 38593, 40001, 5123.456789);
        assert_eq!(r("SUB_PORT").0.as_deref(), Some("38593"));
        assert_eq!(r("PUB_PORT").0.as_deref(), Some("40001"));
        assert_eq!(r("R my_session"), (Some("OK".into()), RemoteEffect::StartRecording("my_session".into())));
        assert_eq!(r("R"), (Some("OK".into()), RemoteEffect::StartRecording(String::new())));
        assert_eq!(r("r"), (Some("OK".into()), RemoteEffect::StopRecording));
        assert_eq!(r("C"), (Some("OK".into()), RemoteEffect::Calibration(true)));
        assert_eq!(r("c"), (Some("OK".into()), RemoteEffect::Calibration(false)));
        assert_eq!(r("Cx").0.as_deref(), Some("Unknown command."));
        assert_eq!(r("T 12.5"), (Some("Timesync successful.".into()), RemoteEffect::SetTime(12.5)));
        assert_eq!(r("T abc").0.as_deref(), Some("'abc' cannot be converted to float."));
        assert_eq!(r("t").0.as_deref(), Some("5123.456789"));
        assert_eq!(r("v").0.as_deref(), Some(PUPIL_VERSION));
        assert_eq!(r("hello").0.as_deref(), Some("Unknown command."));
        assert_eq!(r(""), (None, RemoteEffect::None));
        let multi = vec![b"notify.x".to_vec(), vec![0x80]];
        assert_eq!(remote_reply(&multi, 1, 2, 0.0).0.as_deref(), Some("Message forwarded."));
    }

    #[test]
    fn a_simulator_behind_its_frame_rate_drops_frames_and_takes_each_in_its_own_slot() {
        // Each render takes 120 ms, at 30 fps: about three of four frames
        // cannot be sent in time.
        struct Slow(Arc<std::sync::Mutex<Vec<(u64, f64)>>>);
        impl WorldFeed for Slow {
            fn frame(&mut self, index: u64, t: f64) -> Result<(u32, u32, Vec<u8>), SimError> {
                self.0.lock().unwrap().push((index, t));
                std::thread::sleep(Duration::from_millis(120));
                Ok((8, 8, vec![128; 8 * 8 * 3]))
            }
            fn gaze(&mut self, _t: f64, _sample: u64) -> Option<([f64; 2], f64)> {
                None
            }
            fn camera(&self) -> WorldCamera {
                WorldCamera::default()
            }
        }
        let seen = Arc::new(std::sync::Mutex::new(Vec::new()));
        let cfg = SimConfig { remote_port: 0, fps: 30.0, world: Box::new(Slow(seen.clone())), max_frames: Some(6), ..SimConfig::default() };
        let stats = SimServer::bind(cfg).unwrap().run(&AtomicBool::new(false)).unwrap();
        let seen = seen.lock().unwrap();
        assert_eq!((stats.frames, seen.len()), (6, 6));
        assert!(stats.frames_dropped >= 10, "{stats:?}");
        for w in seen.windows(2) {
            assert!(w[1].0 >= w[0].0 + 3, "frames dropped, not renumbered: {seen:?}");
        }
        // The scene each frame shows is within one period of its index's
        // instant, the time the evaluation scores it at.
        for (i, t) in seen.iter() {
            let slot = *i as f64 / 30.0;
            assert!(slot - 1e-9 <= *t && *t < slot + 1.0 / 30.0, "{seen:?}");
        }
    }

    #[test]
    fn float_repr_like_python() {
        assert_eq!(python_float_repr(5.0), "5.0");
        assert_eq!(python_float_repr(0.1), "0.1");
        assert_eq!(python_float_repr(1234.5), "1234.5");
    }

    #[test]
    fn fixations_repeat_one_id_while_dwelling() {
        let cam = WorldCamera::default();
        let script =
            GazeScript { segments: vec![GazeSegment { x: 0.3, y: 0.3, hold_s: 1.0 }, GazeSegment { x: 0.8, y: 0.7, hold_s: 1.0 }], looped: false, jitter_deg: 0.1, bias_deg: 0.55, confidence: 0.95 };
        let mut g = GazeGenerator::new(script, cam, 7);
        let mut d = OnlineFixationDetector::new(FixationParams::default(), cam);
        let mut out = Vec::new();
        let (mut t, mut next_frame) = (0.0, 0.0);
        while t < 2.2 {
            if let Some((p, c)) = g.sample(t) {
                d.push_gaze(t, p, c);
            }
            if t >= next_frame {
                if let Some(fx) = d.on_world_frame(t) {
                    out.push(fx);
                }
                next_frame += 1.0 / 30.0;
            }
            t += 1.0 / 120.0;
        }
        let ids: Vec<u64> = out.iter().map(|f| f.id).collect();
        let mut distinct = ids.clone();
        distinct.dedup();
        assert_eq!(distinct.len(), 2, "one id per dwell: {ids:?}");
        let first_run: Vec<_> = out.iter().filter(|f| f.id == distinct[0]).collect();
        assert!(first_run.len() > 15, "re-emitted each frame: {}", first_run.len());
        for fx in &first_run {
            assert!((fx.duration - 300.0).abs() < 40.0, "duration stays ≈ min_duration: {}", fx.duration);
            assert!((fx.norm_pos[0] - 0.3).abs() < 0.05 && (fx.norm_pos[1] - 0.3).abs() < 0.05);
        }
        let last = first_run.last().unwrap();
        let dwell = last.timestamp + last.duration / 1000.0 - first_run[0].timestamp;
        assert!(dwell > 0.8 && dwell <= 1.0 + 1e-9, "dwell over the run ≈ hold: {dwell}");
    }

    #[test]
    fn gaze_is_deterministic_from_the_seed() {
        let run = |seed| {
            let mut g = GazeGenerator::new(GazeScript::centre(), WorldCamera::default(), seed);
            (0..50).map(|i| g.sample(i as f64 * 0.01).unwrap().0).collect::<Vec<_>>()
        };
        assert_eq!(run(3), run(3));
        assert_ne!(run(3), run(4));
    }

    #[test]
    fn bias_is_about_the_tracker_accuracy() {
        let cam = WorldCamera::default();
        let mut g = GazeGenerator::new(GazeScript { jitter_deg: 0.0, ..GazeScript::centre() }, cam, 11);
        let (p, _) = g.sample(0.1).unwrap();
        let err = cam.angle_deg(p, [0.5, 0.5]);
        assert!(err > 0.3 && err < 0.8, "{err}");
    }

    #[test]
    fn off_image_gaze_is_clamped_like_pupil() {
        let script = GazeScript { segments: vec![GazeSegment { x: 250.0, y: -3.0, hold_s: 1.0 }], ..GazeScript::centre() };
        let mut g = GazeGenerator::new(script, WorldCamera::default(), 1);
        let (p, _) = g.sample(0.0).unwrap();
        assert_eq!(p[0], 100.0);
        assert!(p[1] < -2.9);
    }

    #[test]
    fn scripts_are_validated() {
        let bad: GazeScript = serde_yaml::from_str("segments: [{x: 0.5, y: 0.5, hold_s: 0}]").unwrap();
        assert!(bad.validate().is_err());
        let empty: GazeScript = serde_yaml::from_str("segments: []").unwrap();
        assert!(empty.validate().is_err());
    }
}
