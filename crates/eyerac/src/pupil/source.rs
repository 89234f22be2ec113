//! The Pupil source: connects to Pupil Capture (or the simulator), keeps the
//! connection alive across restarts, estimates the clock offset, and turns bus
//! messages into schema messages. The dora node is a thin loop around this.

use std::time::{Duration, Instant};

use arrow_buffer::Buffer;

use super::clock::ClockOffset;
use super::frames::{self, FrameFormat};
use super::remote::{RemoteClient, RemoteError};
use super::{BusMessage, Notification, decode};
use crate::schema::{Fixation, FrameRef, Gaze, Image};

#[derive(Debug, Clone)]
pub struct SourceConfig {
    pub host: String,
    pub port: u16,
    /// Format asked of Pupil Capture; frames of any format are decoded anyway.
    pub format: FrameFormat,
    pub gaze: bool,
    pub camera_id: String,
    pub request_timeout: Duration,
    /// How often Pupil Remote is probed (clock sample + restart check).
    pub probe_every: Duration,
    pub max_backoff: Duration,
    /// Receive queue bound, in messages: old frames are dropped, not queued.
    pub receive_hwm: i32,
}

impl Default for SourceConfig {
    fn default() -> Self {
        Self {
            host: "127.0.0.1".into(),
            port: 50020,
            format: FrameFormat::Bgr,
            gaze: false,
            camera_id: "world".into(),
            request_timeout: Duration::from_millis(500),
            probe_every: Duration::from_millis(500),
            max_backoff: Duration::from_secs(1),
            receive_hwm: 16,
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub enum SourceEvent {
    World(Image),
    Fixation(Fixation),
    Gaze(Gaze),
    Connected {
        version: String,
        sub_port: u16,
    },
    Disconnected(String),
    /// A message that could not be used: `kind` is the counter name.
    Dropped {
        kind: &'static str,
        detail: String,
    },
}

struct Connection {
    sub: zmq::Socket,
    sub_port: u16,
    last_probe: Instant,
}

pub struct PupilSource {
    cfg: SourceConfig,
    ctx: zmq::Context,
    remote: RemoteClient,
    conn: Option<Connection>,
    clock: ClockOffset,
    next_attempt: Instant,
    backoff: Duration,
    last_frame: Option<(u64, f64)>,
}

impl PupilSource {
    pub fn new(cfg: SourceConfig) -> Self {
        let ctx = zmq::Context::new();
        let remote = RemoteClient::new(&ctx, &cfg.host, cfg.port, cfg.request_timeout);
        Self { cfg, ctx, remote, conn: None, clock: ClockOffset::default(), next_attempt: Instant::now(), backoff: Duration::from_millis(100), last_frame: None }
    }

    pub fn is_connected(&self) -> bool {
        self.conn.is_some()
    }

    /// Pupil time − host time, once estimated.
    pub fn clock_offset(&self) -> Option<f64> {
        self.clock.offset()
    }

    fn connect(&mut self) -> Result<(String, u16), RemoteError> {
        let version = self.remote.request("v")?;
        let sub_port = self.remote.sub_port()?;
        self.clock.reset();
        for _ in 0..5 {
            self.clock.add(self.remote.time_sample()?);
        }
        let sub = self.ctx.socket(zmq::SUB)?;
        sub.set_linger(0)?;
        sub.set_rcvhwm(self.cfg.receive_hwm)?;
        sub.connect(&format!("tcp://{}:{sub_port}", self.cfg.host))?;
        sub.set_subscribe(b"frame.world")?;
        sub.set_subscribe(b"fixations")?;
        if self.cfg.gaze {
            sub.set_subscribe(b"gaze.")?;
        }
        self.remote.notify(&Notification::new("frame_publishing.set_format").with("format", self.cfg.format.as_str()))?;
        self.conn = Some(Connection { sub, sub_port, last_probe: Instant::now() });
        self.last_frame = None;
        Ok((version, sub_port))
    }

    fn disconnect(&mut self, why: String, out: &mut Vec<SourceEvent>) {
        self.conn = None;
        self.next_attempt = Instant::now() + self.backoff;
        out.push(SourceEvent::Disconnected(why));
    }

    /// Liveness and clock probe; a changed SUB_PORT means Capture restarted.
    fn probe(&mut self, out: &mut Vec<SourceEvent>) {
        let result = self.remote.time_sample().and_then(|s| {
            self.clock.add(s);
            self.remote.sub_port()
        });
        let expected = self.conn.as_ref().map(|c| c.sub_port);
        match result {
            Ok(port) if Some(port) == expected => {
                if let Some(c) = self.conn.as_mut() {
                    c.last_probe = Instant::now();
                }
            }
            Ok(port) => self.disconnect(format!("Pupil Capture restarted (bus port {port})"), out),
            Err(e) => self.disconnect(e.to_string(), out),
        }
    }

    /// Waits up to `timeout` for bus messages and appends what happened.
    pub fn poll(&mut self, timeout: Duration, out: &mut Vec<SourceEvent>) {
        if self.conn.is_none() {
            let now = Instant::now();
            if now < self.next_attempt {
                std::thread::sleep(timeout.min(self.next_attempt - now));
                return;
            }
            match self.connect() {
                Ok((version, sub_port)) => {
                    self.backoff = Duration::from_millis(100);
                    out.push(SourceEvent::Connected { version, sub_port });
                }
                Err(e) => {
                    self.conn = None;
                    self.backoff = (self.backoff * 2).min(self.cfg.max_backoff);
                    self.next_attempt = Instant::now() + self.backoff;
                    out.push(SourceEvent::Disconnected(format!("connect {}: {e}", self.remote.endpoint())));
                }
            }
            return;
        }
        if self.conn.as_ref().is_some_and(|c| c.last_probe.elapsed() >= self.cfg.probe_every) {
            self.probe(out);
            if self.conn.is_none() {
                return;
            }
        }
        let Some(conn) = self.conn.as_ref() else { return };
        let mut items = [conn.sub.as_poll_item(zmq::POLLIN)];
        if zmq::poll(&mut items, timeout.as_millis() as i64).is_err() || !items[0].is_readable() {
            return;
        }
        // Drain what is queued, bounded so probes and stop events stay timely.
        let mut queued = Vec::new();
        while queued.len() < 64 {
            match conn.sub.recv_multipart(zmq::DONTWAIT) {
                Ok(f) => queued.push(f),
                Err(_) => break,
            }
        }
        for frames in queued {
            let event = self.convert(frames);
            out.push(event);
        }
    }

    fn frame_ref(&self, index: u64, timestamp: f64) -> FrameRef {
        FrameRef { camera_id: self.cfg.camera_id.clone(), frame_index: index, timestamp, host_timestamp: self.clock.to_host(timestamp).unwrap_or(f64::NAN) }
    }

    fn convert(&mut self, frames: Vec<Vec<u8>>) -> SourceEvent {
        let dropped = |kind, detail: String| SourceEvent::Dropped { kind, detail };
        let msg = match decode_owned(frames) {
            Ok(m) => m,
            Err(e) => return dropped(e.kind(), e.to_string()),
        };
        match msg {
            BusMessage::Frame(h, blob) if h.topic == "frame.world" => {
                if let Some((index, ts)) = self.last_frame
                    && (h.index <= index || h.timestamp < ts)
                {
                    // Not fatal (a re-based clock does this) but consumers pair by time.
                    eprintln!("pupil-source: world frame {} at {} after {index} at {ts}", h.index, h.timestamp);
                }
                self.last_frame = Some((h.index, h.timestamp));
                match frames::decode(&h.format, h.width, h.height, blob) {
                    Ok(px) => {
                        SourceEvent::World(Image { width: px.width, height: px.height, encoding: px.encoding.into(), data: Buffer::from_vec(px.data), frame: self.frame_ref(h.index, h.timestamp) })
                    }
                    Err(e) => dropped(e.kind(), format!("frame {}: {e}", h.index)),
                }
            }
            BusMessage::Fixation(f) => {
                let host = self.clock.to_host(f.timestamp).unwrap_or(f64::NAN);
                SourceEvent::Fixation(fixation_message(f, host))
            }
            BusMessage::Gaze(g) => SourceEvent::Gaze(Gaze {
                topic: g.topic,
                timestamp: g.timestamp,
                host_timestamp: self.clock.to_host(g.timestamp).unwrap_or(f64::NAN),
                norm_x: g.norm_pos[0],
                norm_y: g.norm_pos[1],
                confidence: g.confidence,
            }),
            BusMessage::Frame(h, _) => dropped("unexpected-topic", h.topic),
            BusMessage::Notification(n) => dropped("unexpected-topic", format!("notify.{}", n.subject)),
            BusMessage::Other(t) => dropped("unexpected-topic", t),
        }
    }
}

/// [`decode`] that moves the image blob instead of copying it.
fn decode_owned(mut frames: Vec<Vec<u8>>) -> Result<BusMessage, super::DecodeError> {
    let blob = if frames.len() > 2 && frames[0].starts_with(b"frame.") { std::mem::take(&mut frames[2]) } else { Vec::new() };
    match decode(&frames)? {
        BusMessage::Frame(h, _) => Ok(BusMessage::Frame(h, blob)),
        other => Ok(other),
    }
}

/// A fixation datum off the bus as the message the source sends, with its
/// window start on the host clock (`host_timestamp`).
pub fn fixation_message(f: crate::pupil::FixationDatum, host_timestamp: f64) -> Fixation {
    Fixation {
        id: f.id,
        timestamp: f.timestamp,
        host_timestamp,
        norm_x: f.norm_pos[0],
        norm_y: f.norm_pos[1],
        duration_ms: f.duration,
        dispersion_deg: f.dispersion,
        confidence: f.confidence,
        method: f.method,
    }
}
