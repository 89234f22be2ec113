//! The recording of what would be heard, where there is no audio device:
//! a WAV file and a log line per cue.

use std::io::Write;
use std::path::{Path, PathBuf};

use super::*;

/// What was played for a cue, and when (seconds from the recording's start).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Played {
    pub kind: String,
    pub selection_id: u64,
    pub text: String,
    /// The earcon's start.
    pub start_s: f64,
    /// Earcon and phrase, as planned (a phrase may be cut by the next cue).
    pub duration_s: f64,
    /// From the cue's own timestamp (host clock) to the earcon's start.
    pub latency_ms: f64,
}

impl Played {
    /// `sound` for `cue`, its earcon starting at `start_s` — host time
    /// `start_host` (for the latency).
    pub(super) fn of(cue: &Cue, sound: &Sound, start_s: f64, start_host: f64) -> Self {
        Self { kind: cue.kind.as_str().into(), selection_id: cue.selection_id, text: cue.text.clone(), start_s, duration_s: sound.duration_s(), latency_ms: (start_host - cue.timestamp) * 1e3 }
    }
}

/// A recording of what would be heard: each earcon at the instant its cue
/// arrived (after the previous earcon, never into it), its phrase after it
/// until the next cue cuts in. Earcons are written at once, so the file is
/// valid after every cue; a phrase when the next cue (or the end) says how
/// much of it was heard.
pub struct Timeline {
    writer: hound::WavWriter<std::io::BufWriter<std::fs::File>>,
    log: std::fs::File,
    log_path: PathBuf,
    /// Host time of sample 0.
    origin: f64,
    written: usize,
    /// The last cue's phrase, from sample `.0` on.
    pending: Option<(usize, Vec<i16>)>,
    /// Phrases cut short by a later cue.
    pub cut_phrases: usize,
}

impl Timeline {
    /// A recording at `path` (and its log at `path` + `.jsonl`) starting at
    /// host time `origin`.
    pub fn create(path: &Path, origin: f64) -> Result<Self, FeedbackError> {
        let writer = hound::WavWriter::create(path, wav_spec()).map_err(|source| FeedbackError::Wav { path: path.to_path_buf(), source })?;
        let log_path = log_path(path);
        let log = std::fs::File::create(&log_path).map_err(|source| FeedbackError::Io { path: log_path.clone(), source })?;
        Ok(Self { writer, log, log_path, origin, written: 0, pending: None, cut_phrases: 0 })
    }

    fn write(&mut self, from: usize, samples: &[i16]) -> Result<(), FeedbackError> {
        let io = |e: hound::Error| FeedbackError::Encode(e.to_string());
        for _ in self.written..from {
            self.writer.write_sample(0i16).map_err(io)?;
        }
        for &v in samples {
            self.writer.write_sample(v).map_err(io)?;
        }
        self.written = self.written.max(from) + samples.len();
        Ok(())
    }

    /// The pending phrase, up to sample `until` (faded out where cut).
    fn flush_phrase(&mut self, until: usize) -> Result<(), FeedbackError> {
        let Some((at, mut words)) = self.pending.take() else { return Ok(()) };
        let keep = until.saturating_sub(at).min(words.len());
        if keep == 0 {
            self.cut_phrases += 1;
            return Ok(());
        }
        if keep < words.len() {
            self.cut_phrases += 1;
            words.truncate(keep);
            let fade = ms(RAMP_MS).min(keep);
            for k in 0..fade {
                let i = keep - fade + k;
                words[i] = (words[i] as f32 * (1.0 - k as f32 / fade as f32)) as i16;
            }
        }
        self.write(at, &words)
    }

    /// Places `sound` for `cue`, arrived at host time `now`.
    pub fn place(&mut self, cue: &Cue, sound: &Sound, now: f64) -> Result<Played, FeedbackError> {
        let at = (((now - self.origin).max(0.0)) * SAMPLE_RATE as f64).round() as usize;
        // The previous phrase stops a gap before this earcon.
        self.flush_phrase(at.saturating_sub(ms(CUE_GAP_MS)))?;
        let start = at.max(if self.written == 0 { 0 } else { self.written + ms(CUE_GAP_MS) });
        self.write(start, &sound.earcon)?;
        if !sound.phrase.is_empty() {
            self.pending = Some((self.written + sound.phrase_offset(), sound.phrase.clone()));
        }
        self.writer.flush().map_err(|e| FeedbackError::Encode(e.to_string()))?;
        let start_s = start as f64 / SAMPLE_RATE as f64;
        let played = Played::of(cue, sound, start_s, self.origin + start_s);
        let line = serde_json::to_string(&played).map_err(|e| FeedbackError::Encode(e.to_string()))?;
        writeln!(self.log, "{line}").map_err(|source| FeedbackError::Io { path: self.log_path.clone(), source })?;
        Ok(played)
    }

    /// Writes the last phrase whole and closes the file.
    pub fn finish(mut self) -> Result<(), FeedbackError> {
        self.flush_phrase(usize::MAX)?;
        self.writer.finalize().map_err(|e| FeedbackError::Encode(e.to_string()))
    }
}

/// The log written beside a recording.
pub fn log_path(wav: &Path) -> PathBuf {
    let mut p = wav.as_os_str().to_owned();
    p.push(".jsonl");
    PathBuf::from(p)
}

/// The samples of a WAV file written by [`Timeline`].
pub fn read_wav(path: &Path) -> Result<Vec<i16>, FeedbackError> {
    let wav = |source| FeedbackError::Wav { path: path.to_path_buf(), source };
    let mut r = hound::WavReader::open(path).map_err(wav)?;
    if r.spec().sample_rate != SAMPLE_RATE || r.spec().channels != 1 {
        return Err(FeedbackError::WavFormat { path: path.to_path_buf(), found: format!("{:?}", r.spec()), expected: format!("mono at {SAMPLE_RATE} Hz") });
    }
    r.samples::<i16>().collect::<Result<_, _>>().map_err(wav)
}
