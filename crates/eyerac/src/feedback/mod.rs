//! Feedback to the user: a person who can only move their eyes has no other
//! way to know the system understood them (the paper's auditory cues
//! "greatly facilitated interaction"). Each gaze-cursor cue gets a distinct
//! short earcon — rising for progress, falling for "nothing was sent" —
//! optionally followed by a spoken phrase from a local text-to-speech
//! engine (espeak-ng). Sounds go to an audio player, or, where there is no
//! audio device (CI), onto a timeline written as a WAV file so that tests
//! can check what would have been heard, and when.
//!
//! [`identify`] reads a recording back into cues: the earcons are built
//! from a few well-separated tones so that this is unambiguous.

use std::path::{Path, PathBuf};

use arrow_array::Array;

use crate::component::{Component, Dropped, Reaction};
use crate::schema::{Cue, CueKind, Message};

mod earcon;
mod player;
mod setup;
mod speech;
mod timeline;

pub use earcon::{Heard, earcon, identify, synthesize};
pub use player::{Player, wav_bytes};
pub use speech::{Speech, phrase};
pub use timeline::{Played, Timeline, log_path, read_wav};

/// A sound that could not be made, recorded or played. The earcon of a cue
/// is never lost to a phrase's problem ([`Sound::of`] reports that apart).
#[derive(Debug, thiserror::Error)]
pub enum FeedbackError {
    #[error("text-to-speech engine {engine:?}: {why}")]
    Speech { engine: String, why: String },
    #[error("{}: {source}", path.display())]
    Wav { path: PathBuf, source: hound::Error },
    #[error("{}: {found}, expected {expected}", path.display())]
    WavFormat { path: PathBuf, found: String, expected: String },
    #[error("{}: {source}", path.display())]
    Io { path: PathBuf, source: std::io::Error },
    /// An in-memory WAV or the recording's log line.
    #[error("writing a sound: {0}")]
    Encode(String),
    #[error("audio player {program:?}: {why}")]
    Player { program: String, why: String },
    #[error("empty audio player command")]
    NoPlayer,
    #[error("audio player thread ended")]
    PlayerGone,
    /// A setting that cannot be used (its name, value and what it must be).
    #[error(transparent)]
    Setting(#[from] crate::settings::SettingError),
}

/// Samples per second: espeak-ng's own rate, so speech needs no resampling.
pub const SAMPLE_RATE: u32 = 22_050;
/// One earcon tone, and the silence between its tones.
pub const TONE_MS: u32 = 90;
pub const TONE_GAP_MS: u32 = 25;
/// Silence kept between two cues' sounds, so each stays distinct.
pub const CUE_GAP_MS: u32 = 150;
const AMPLITUDE: f32 = 0.35;
const RAMP_MS: u32 = 6;

/// The tones earcons are made of (Hz): far enough apart that a 90 ms tone
/// is told from its neighbours without doubt.
pub const TONES: [f32; 8] = [440.0, 554.0, 659.0, 784.0, 988.0, 1175.0, 1319.0, 1568.0];

/// 16-bit mono at [`SAMPLE_RATE`]: every WAV this module writes.
fn wav_spec() -> hound::WavSpec {
    hound::WavSpec { channels: 1, sample_rate: SAMPLE_RATE, bits_per_sample: 16, sample_format: hound::SampleFormat::Int }
}

fn ms(n: u32) -> usize {
    (SAMPLE_RATE as u64 * n as u64 / 1000) as usize
}

/// The sound for one cue: its earcon, then (optionally) the spoken phrase.
/// The earcon always sounds whole; the phrase gives way to the next cue —
/// a user who hears "sent" three seconds late has been misinformed.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Sound {
    pub earcon: Vec<i16>,
    pub phrase: Vec<i16>,
}

impl Sound {
    pub fn of(cue: &Cue, speech: Option<(&Speech, &Path)>) -> (Self, Option<FeedbackError>) {
        let earcon = synthesize(cue.kind);
        let mut problem = None;
        let mut phrase_samples = Vec::new();
        if let Some((engine, scratch)) = speech {
            let text = phrase(cue);
            if !text.is_empty() {
                match engine.say(&text, scratch) {
                    Ok(words) => phrase_samples = words,
                    Err(e) => problem = Some(e),
                }
            }
        }
        (Self { earcon, phrase: phrase_samples }, problem)
    }
    pub fn duration_s(&self) -> f64 {
        (self.earcon.len() + self.phrase_offset() + self.phrase.len()) as f64 / SAMPLE_RATE as f64
    }
    /// Silence between earcon and phrase (none without a phrase).
    fn phrase_offset(&self) -> usize {
        if self.phrase.is_empty() { 0 } else { ms(PHRASE_GAP_MS) }
    }
}

/// Silence between an earcon and its phrase: longer than a tone gap, so
/// the phrase is not heard as part of the earcon.
pub const PHRASE_GAP_MS: u32 = 60;

/// Where sounds go.
pub enum Sink {
    /// An audio device, through a player command.
    Player(Player),
    /// A WAV recording (no audio device: CI, a headless wheelchair computer under test).
    Wav(Timeline),
    /// Nothing (logged only).
    Silent,
}

/// The feedback node's logic: a cue in, its sound out, what was played
/// and the latency kept.
pub struct Feedback {
    pub sink: Sink,
    pub speech: Option<Speech>,
    scratch: PathBuf,
    pub latencies_ms: Vec<f64>,
}

impl Feedback {
    pub fn new(sink: Sink, speech: Option<Speech>) -> Self {
        let scratch = std::env::temp_dir().join(format!("eyerac-feedback-{}.wav", std::process::id()));
        Self { sink, speech, scratch, latencies_ms: Vec::new() }
    }

    /// Plays `cue` (arrived at host time `now`). Ok: what was played and,
    /// if the phrase could not be spoken, why (the earcon still sounds).
    pub fn on_cue(&mut self, cue: &Cue, now: f64) -> Result<(Played, Option<FeedbackError>), FeedbackError> {
        let (sound, speech_problem) = Sound::of(cue, self.speech.as_ref().map(|s| (s, self.scratch.as_path())));
        // Placed after synthesis (speech takes tens of milliseconds), which
        // is part of the latency the user hears.
        let at = crate::clock::host_now().max(now);
        let played = match &mut self.sink {
            Sink::Wav(t) => t.place(cue, &sound, at)?,
            Sink::Player(p) => {
                // Queued to the player now; a device's own buffering is not seen.
                p.play(&sound)?;
                Played::of(cue, &sound, at, at)
            }
            Sink::Silent => Played::of(cue, &sound, at, at),
        };
        self.latencies_ms.push(played.latency_ms);
        Ok((played, speech_problem))
    }

    /// The end: the recording written out (a WAV sink), the scratch file
    /// removed; silent from then on.
    pub fn close(&mut self) -> Result<(), FeedbackError> {
        let _ = std::fs::remove_file(&self.scratch);
        match std::mem::replace(&mut self.sink, Sink::Silent) {
            Sink::Wav(t) => t.finish(),
            _ => Ok(()),
        }
    }
}

/// Input `cue`; no outputs: each cue heard, what was played logged and
/// counted (`played-<kind>`, `speech-failed`), and at the end the cue →
/// sound latencies and the recording closed.
impl Component for Feedback {
    fn name(&self) -> &'static str {
        "feedback"
    }

    fn on_input(&mut self, input: &str, data: &dyn Array, now: f64) -> Result<Reaction, Dropped> {
        if input != "cue" {
            return Err(Dropped::bad_input(input, "unexpected input"));
        }
        let cue = Cue::from_arrow(data).map_err(|e| Dropped::bad_input(input, e))?;
        let (played, problem) = self.on_cue(&cue, now).map_err(|e| Dropped { kind: "audio-error", why: e.to_string() })?;
        let mut r = Reaction::default();
        r.event(format!("played-{}", played.kind));
        r.log.push(format!("{} {:?} (selection {}), {:.0} ms after the cue", played.kind, played.text, played.selection_id, played.latency_ms));
        if let Some(p) = problem {
            r.event("speech-failed");
            r.log.push(format!("phrase not spoken: {p}"));
        }
        Ok(r)
    }

    fn finish(&mut self) -> Result<Reaction, crate::component::FinishError> {
        let mut r = Reaction::default();
        let l = &self.latencies_ms;
        if !l.is_empty() {
            let p = |q| crate::stats::percentile(l, q);
            r.log.push(format!("cue → sound start p50 {:.1} ms, p95 {:.1} ms, max {:.1} ms over {} cues", p(0.5), p(0.95), p(1.0), l.len()));
        }
        self.close()?;
        Ok(r)
    }
}

#[cfg(test)]
mod tests;
