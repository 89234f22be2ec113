//! Pupil Core network protocol: bus message decoding, world-frame formats,
//! the Pupil Remote client and clock-offset estimation. Facts follow the
//! Pupil Capture source, not the public docs (see docs/pupil-core.md).

pub mod clock;
pub mod frames;
pub mod remote;
pub mod source;
pub mod source_component;

use serde::{Deserialize, Serialize};

/// Header of a `frame.world` (or `frame.eye.N`) message, frame 1 of 3.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FrameHeader {
    pub topic: String,
    pub width: u32,
    pub height: u32,
    pub index: u64,
    pub timestamp: f64,
    pub format: String,
}

/// A `fixations` datum as Pupil's online detector publishes it. Field order
/// matches Pupil's so our encoder (the simulator) writes the same bytes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FixationDatum {
    pub topic: String,
    pub norm_pos: [f64; 2],
    pub dispersion: f64,
    #[serde(default)]
    pub method: String,
    #[serde(default)]
    pub base_data: Vec<(String, f64)>,
    pub timestamp: f64,
    pub duration: f64,
    pub confidence: f64,
    pub id: u64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gaze_point_3d: Option<[f64; 3]>,
}

/// A `gaze.*` datum (the fields we use).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GazeDatum {
    pub topic: String,
    pub norm_pos: [f64; 2],
    pub confidence: f64,
    pub timestamp: f64,
}

/// A notification: `subject` plus whatever else the sender put in the map.
#[derive(Debug, Clone, PartialEq)]
pub struct Notification {
    pub subject: String,
    pub fields: Vec<(String, rmpv::Value)>,
}

impl Notification {
    pub fn new(subject: &str) -> Self {
        Self { subject: subject.into(), fields: Vec::new() }
    }
    pub fn with(mut self, key: &str, value: impl Into<rmpv::Value>) -> Self {
        self.fields.push((key.into(), value.into()));
        self
    }
    pub fn get(&self, key: &str) -> Option<&rmpv::Value> {
        self.fields.iter().find(|(k, _)| k == key).map(|(_, v)| v)
    }
    /// msgpack map with `subject` first, string keys, str values as str.
    pub fn encode(&self) -> Vec<u8> {
        let mut map = vec![(rmpv::Value::from("subject"), rmpv::Value::from(self.subject.as_str()))];
        map.extend(self.fields.iter().map(|(k, v)| (rmpv::Value::from(k.as_str()), v.clone())));
        let mut out = Vec::new();
        rmpv::encode::write_value(&mut out, &rmpv::Value::Map(map)).expect("writing to a Vec");
        out
    }
    /// The two frames Pupil Remote expects: `notify.<subject>`, payload.
    pub fn to_frames(&self) -> [Vec<u8>; 2] {
        [format!("notify.{}", self.subject).into_bytes(), self.encode()]
    }
}

/// One decoded bus message.
#[derive(Debug, Clone, PartialEq)]
pub enum BusMessage {
    /// `frame.*`: header and the raw image blob.
    Frame(FrameHeader, Vec<u8>),
    Fixation(FixationDatum),
    Gaze(GazeDatum),
    Notification(Notification),
    /// A topic we do not interpret (Pupil publishes many).
    Other(String),
}

/// Why a bus message was dropped. Each variant is counted by the source node.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DecodeError {
    #[error("message has {0} frames, expected at least 2")]
    TooFewFrames(usize),
    #[error("topic is not UTF-8")]
    TopicNotUtf8,
    #[error("payload of `{topic}` is not a valid msgpack map: {reason}")]
    Payload { topic: String, reason: String },
    #[error("`{topic}` payload names topic `{inner}`")]
    TopicMismatch { topic: String, inner: String },
    #[error("frame message without its image blob")]
    MissingBlob,
    #[error("non-finite or out-of-range value in `{0}`")]
    BadValue(String),
}

impl DecodeError {
    /// Short stable name, for drop counters.
    pub fn kind(&self) -> &'static str {
        match self {
            Self::TooFewFrames(_) => "too-few-frames",
            Self::TopicNotUtf8 => "topic-not-utf8",
            Self::Payload { .. } => "bad-payload",
            Self::TopicMismatch { .. } => "topic-mismatch",
            Self::MissingBlob => "missing-blob",
            Self::BadValue(_) => "bad-value",
        }
    }
}

fn payload<T: for<'de> Deserialize<'de>>(topic: &str, bytes: &[u8]) -> Result<T, DecodeError> {
    rmp_serde::from_slice(bytes).map_err(|e| DecodeError::Payload { topic: topic.into(), reason: e.to_string() })
}

fn finite(topic: &str, values: &[f64]) -> Result<(), DecodeError> {
    if values.iter().all(|v| v.is_finite()) { Ok(()) } else { Err(DecodeError::BadValue(topic.into())) }
}

/// Decodes one multipart bus message. Never panics; every failure is a
/// [`DecodeError`] the caller counts.
pub fn decode(frames: &[Vec<u8>]) -> Result<BusMessage, DecodeError> {
    if frames.len() < 2 {
        return Err(DecodeError::TooFewFrames(frames.len()));
    }
    let topic = std::str::from_utf8(&frames[0]).map_err(|_| DecodeError::TopicNotUtf8)?;
    let body = &frames[1];
    if topic.starts_with("frame.") {
        let h: FrameHeader = payload(topic, body)?;
        if h.topic != topic {
            return Err(DecodeError::TopicMismatch { topic: topic.into(), inner: h.topic });
        }
        finite(topic, &[h.timestamp])?;
        let blob = frames.get(2).ok_or(DecodeError::MissingBlob)?;
        return Ok(BusMessage::Frame(h, blob.clone()));
    }
    if topic == "fixations" {
        let f: FixationDatum = payload(topic, body)?;
        finite(topic, &[f.norm_pos[0], f.norm_pos[1], f.timestamp, f.duration, f.dispersion, f.confidence])?;
        return Ok(BusMessage::Fixation(f));
    }
    if topic.starts_with("gaze.") {
        let g: GazeDatum = payload(topic, body)?;
        finite(topic, &[g.norm_pos[0], g.norm_pos[1], g.timestamp, g.confidence])?;
        return Ok(BusMessage::Gaze(g));
    }
    if let Some(rest) = topic.strip_prefix("notify.") {
        let value = rmpv::decode::read_value(&mut &body[..]).map_err(|e| DecodeError::Payload { topic: topic.into(), reason: e.to_string() })?;
        let rmpv::Value::Map(entries) = value else {
            return Err(DecodeError::Payload { topic: topic.into(), reason: "not a map".into() });
        };
        let mut subject = None;
        let mut fields = Vec::new();
        for (k, v) in entries {
            let Some(k) = k.as_str().map(str::to_string) else {
                return Err(DecodeError::Payload { topic: topic.into(), reason: "non-string key".into() });
            };
            if k == "subject" {
                subject = v.as_str().map(str::to_string);
            } else {
                fields.push((k, v));
            }
        }
        let subject = subject.unwrap_or_else(|| rest.to_string());
        return Ok(BusMessage::Notification(Notification { subject, fields }));
    }
    Ok(BusMessage::Other(topic.to_string()))
}

/// Encodes a serde struct as Pupil does: a msgpack map with named fields.
pub fn encode_named<T: Serialize>(value: &T) -> Vec<u8> {
    rmp_serde::to_vec_named(value).expect("plain structs always encode")
}

#[cfg(test)]
mod tests;
