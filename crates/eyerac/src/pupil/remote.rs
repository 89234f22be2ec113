//! Pupil Remote client (ZMQ REQ) that never blocks forever: every request has
//! a timeout, and a lost reply drops the socket so the next request starts a
//! fresh REQ (a REQ socket that missed a reply is stuck in lockstep).

use std::time::Duration;

use super::Notification;
use super::clock::{ClockSample, host_now};

#[derive(Debug, thiserror::Error)]
pub enum RemoteError {
    #[error("no reply from Pupil Remote at {0} within {1:?}")]
    Timeout(String, Duration),
    #[error("zmq: {0}")]
    Zmq(#[from] zmq::Error),
    #[error("unexpected reply to `{request}`: {reply:?}")]
    Unexpected { request: String, reply: String },
    #[error("refusing to send an empty request (Pupil Remote never answers one)")]
    Empty,
}

pub struct RemoteClient {
    ctx: zmq::Context,
    endpoint: String,
    timeout: Duration,
    sock: Option<zmq::Socket>,
}

impl RemoteClient {
    pub fn new(ctx: &zmq::Context, host: &str, port: u16, timeout: Duration) -> Self {
        Self { ctx: ctx.clone(), endpoint: format!("tcp://{host}:{port}"), timeout, sock: None }
    }

    pub fn endpoint(&self) -> &str {
        &self.endpoint
    }

    fn socket(&mut self) -> Result<&zmq::Socket, RemoteError> {
        if self.sock.is_none() {
            let s = self.ctx.socket(zmq::REQ)?;
            let ms = self.timeout.as_millis().min(i32::MAX as u128) as i32;
            s.set_linger(0)?;
            s.set_rcvtimeo(ms)?;
            s.set_sndtimeo(ms)?;
            s.connect(&self.endpoint)?;
            self.sock = Some(s);
        }
        Ok(self.sock.as_ref().expect("just set"))
    }

    fn exchange(&mut self, frames: &[&[u8]]) -> Result<String, RemoteError> {
        let (endpoint, timeout) = (self.endpoint.clone(), self.timeout);
        let result = (|| {
            let s = self.socket()?;
            s.send_multipart(frames.iter().copied(), 0)?;
            match s.recv_bytes(0) {
                Ok(b) => Ok(String::from_utf8_lossy(&b).into_owned()),
                Err(zmq::Error::EAGAIN) => Err(RemoteError::Timeout(endpoint, timeout)),
                Err(e) => Err(e.into()),
            }
        })();
        if result.is_err() {
            self.sock = None; // lockstep broken: recreate on next use
        }
        result
    }

    /// One single-frame command, e.g. `SUB_PORT`, `t`, `v`.
    pub fn request(&mut self, cmd: &str) -> Result<String, RemoteError> {
        if cmd.is_empty() {
            return Err(RemoteError::Empty);
        }
        self.exchange(&[cmd.as_bytes()])
    }

    fn port(&mut self, cmd: &str) -> Result<u16, RemoteError> {
        let reply = self.request(cmd)?;
        reply.trim().parse().map_err(|_| RemoteError::Unexpected { request: cmd.into(), reply })
    }

    pub fn sub_port(&mut self) -> Result<u16, RemoteError> {
        self.port("SUB_PORT")
    }

    pub fn pub_port(&mut self) -> Result<u16, RemoteError> {
        self.port("PUB_PORT")
    }

    /// A `t` round trip, bracketed by host times.
    pub fn time_sample(&mut self) -> Result<ClockSample, RemoteError> {
        let host_send = host_now();
        let reply = self.request("t")?;
        let host_recv = host_now();
        let pupil = reply.trim().parse::<f64>().ok().filter(|v| v.is_finite()).ok_or(RemoteError::Unexpected { request: "t".into(), reply })?;
        Ok(ClockSample { host_send, pupil, host_recv })
    }

    /// Sends a notification as the two-frame request Pupil Remote forwards.
    pub fn notify(&mut self, n: &Notification) -> Result<(), RemoteError> {
        let [topic, payload] = n.to_frames();
        let reply = self.exchange(&[&topic, &payload])?;
        if reply == "Message forwarded." { Ok(()) } else { Err(RemoteError::Unexpected { request: topic_str(&topic), reply }) }
    }
}

fn topic_str(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}
