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

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use crate::schema::{Cue, CueKind};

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

/// The earcon of each cue, as tone frequencies in order. Rising: the system
/// progressed (selected, sent); falling: it stopped or sent nothing.
pub fn earcon(kind: CueKind) -> &'static [f32] {
    match kind {
        CueKind::Selected => &[659.0, 988.0],
        // A question: rises, then holds, as if waiting.
        CueKind::Confirm => &[659.0, 784.0, 784.0],
        CueKind::SecondarySelected => &[659.0, 988.0, 1319.0],
        CueKind::Sent => &[784.0, 1175.0, 1568.0],
        CueKind::Rejected => &[554.0, 440.0],
        CueKind::Cancelled => &[988.0, 659.0, 440.0],
        CueKind::RobotDone => &[1568.0, 1568.0],
        CueKind::Timeout => &[440.0, 440.0],
        // An alarm: high-low-high, unlike any progress or stop.
        CueKind::Fault => &[1175.0, 440.0, 1175.0],
        CueKind::Recovered => &[440.0, 784.0],
    }
}

/// 16-bit mono at [`SAMPLE_RATE`]: every WAV this module writes.
fn wav_spec() -> hound::WavSpec {
    hound::WavSpec { channels: 1, sample_rate: SAMPLE_RATE, bits_per_sample: 16, sample_format: hound::SampleFormat::Int }
}

fn ms(n: u32) -> usize {
    (SAMPLE_RATE as u64 * n as u64 / 1000) as usize
}

/// The earcon's samples (16-bit mono at [`SAMPLE_RATE`]).
pub fn synthesize(kind: CueKind) -> Vec<i16> {
    let (n, ramp) = (ms(TONE_MS), ms(RAMP_MS));
    let mut out = Vec::new();
    for (i, &hz) in earcon(kind).iter().enumerate() {
        if i > 0 {
            out.extend(std::iter::repeat_n(0, ms(TONE_GAP_MS)));
        }
        for k in 0..n {
            // Raised-cosine ends: no clicks.
            let edge = k.min(n - 1 - k);
            let env = if edge < ramp { 0.5 - 0.5 * (std::f32::consts::PI * edge as f32 / ramp as f32).cos() } else { 1.0 };
            let s = (2.0 * std::f32::consts::PI * hz * k as f32 / SAMPLE_RATE as f32).sin();
            out.push((s * env * AMPLITUDE * i16::MAX as f32) as i16);
        }
    }
    out
}

/// The phrase to speak for a cue: its text without the parenthesised
/// technical reason ("no matching object, look again (…)").
pub fn phrase(cue: &Cue) -> String {
    let t = cue.text.split(" (").next().unwrap_or("").trim();
    t.replace('—', ",")
}

/// A local text-to-speech engine run as a command (`espeak-ng`), writing a
/// WAV file it is given with `-w`.
#[derive(Debug, Clone)]
pub struct Speech {
    pub engine: String,
    pub voice: String,
    /// Words per minute.
    pub rate: u32,
}

impl Speech {
    /// Speaks `text` to samples at [`SAMPLE_RATE`]; an error names the
    /// engine and what went wrong.
    pub fn say(&self, text: &str, scratch: &Path) -> Result<Vec<i16>, FeedbackError> {
        let engine = |why: String| FeedbackError::Speech { engine: self.engine.clone(), why };
        let out = Command::new(&self.engine)
            .args(["-v", &self.voice, "-s", &self.rate.to_string(), "-w"])
            .arg(scratch)
            .arg("--")
            .arg(text)
            .stdin(Stdio::null())
            .output()
            .map_err(|e| engine(e.to_string()))?;
        if !out.status.success() {
            return Err(engine(format!("failed ({}): {}", out.status, String::from_utf8_lossy(&out.stderr).trim())));
        }
        let wav = |source| FeedbackError::Wav { path: scratch.to_path_buf(), source };
        let mut r = hound::WavReader::open(scratch).map_err(wav)?;
        let spec = r.spec();
        if spec.channels != 1 || spec.bits_per_sample != 16 || spec.sample_format != hound::SampleFormat::Int {
            return Err(FeedbackError::WavFormat { path: scratch.to_path_buf(), found: format!("{spec:?} from {}", self.engine), expected: "16-bit mono".into() });
        }
        let s: Vec<i16> = r.samples::<i16>().collect::<Result<_, _>>().map_err(wav)?;
        Ok(resample(&s, spec.sample_rate))
    }
}

/// Linear resampling to [`SAMPLE_RATE`] (an engine with another rate).
fn resample(s: &[i16], from: u32) -> Vec<i16> {
    if from == SAMPLE_RATE || s.is_empty() {
        return s.to_vec();
    }
    let n = (s.len() as u64 * SAMPLE_RATE as u64 / from as u64) as usize;
    (0..n)
        .map(|i| {
            let x = i as f64 * from as f64 / SAMPLE_RATE as f64;
            let (j, f) = (x.floor() as usize, x.fract());
            let a = s[j.min(s.len() - 1)] as f64;
            let b = s[(j + 1).min(s.len() - 1)] as f64;
            (a + (b - a) * f) as i16
        })
        .collect()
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
    fn of(cue: &Cue, sound: &Sound, start_s: f64, start_host: f64) -> Self {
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

/// A sound heard in a recording: an earcon (its cue) or something else
/// (speech), with its start in seconds.
#[derive(Debug, Clone, PartialEq)]
pub struct Heard {
    pub start_s: f64,
    pub kind: Option<CueKind>,
}

/// Power of `s` at `hz` (Goertzel), per sample.
fn goertzel(s: &[f32], hz: f32) -> f32 {
    let w = 2.0 * std::f32::consts::PI * hz / SAMPLE_RATE as f32;
    let c = 2.0 * w.cos();
    let (mut a, mut b) = (0.0f32, 0.0f32);
    for &x in s {
        let y = x + c * a - b;
        b = a;
        a = y;
    }
    (a * a + b * b - c * a * b) / (s.len() as f32 * s.len() as f32)
}

/// Reads a recording back: sounds are runs of non-silence; those within a
/// tone gap of each other are one earcon, told by its tones' frequencies.
/// A run that is not one clean tone (speech) is heard with `kind: None`.
pub fn identify(samples: &[i16]) -> Vec<Heard> {
    // 5 ms frames: loud or quiet.
    let frame = ms(5);
    let loud: Vec<bool> = samples.chunks(frame).map(|c| c.iter().map(|&v| (v as f32).abs()).fold(0.0, f32::max) > 300.0).collect();
    // Runs of loud frames, joined across gaps shorter than a tone gap + a frame.
    let mut runs: Vec<(usize, usize)> = Vec::new();
    for (i, &l) in loud.iter().enumerate() {
        if !l {
            continue;
        }
        match runs.last_mut() {
            Some(r) if i - r.1 <= 1 => r.1 = i + 1,
            _ => runs.push((i, i + 1)),
        }
    }
    let tone_frames = (TONE_MS / 5) as usize;
    let join = ((TONE_GAP_MS + 10) / 5) as usize;
    // Group runs into sounds: a tone's run, then the next within `join`.
    let mut sounds: Vec<Vec<(usize, usize)>> = Vec::new();
    for r in runs {
        match sounds.last_mut() {
            Some(g) if r.0 - g.last().map_or(0, |l| l.1) <= join => g.push(r),
            _ => sounds.push(vec![r]),
        }
    }
    let f32s: Vec<f32> = samples.iter().map(|&v| v as f32 / i16::MAX as f32).collect();
    sounds
        .into_iter()
        .map(|g| {
            let start_s = (g[0].0 * frame) as f64 / SAMPLE_RATE as f64;
            // An earcon: every run a tone's length and one clean frequency.
            let tones: Option<Vec<f32>> = g
                .iter()
                .map(|&(a, b)| {
                    if (b - a).abs_diff(tone_frames) > 2 {
                        return None;
                    }
                    let s = &f32s[(a * frame).min(f32s.len())..(b * frame).min(f32s.len())];
                    let energy = s.iter().map(|x| x * x).sum::<f32>() / s.len().max(1) as f32;
                    let (best, p) = TONES.iter().map(|&hz| (hz, goertzel(s, hz))).max_by(|a, b| a.1.total_cmp(&b.1))?;
                    // A pure tone of amplitude A: Goertzel A²/4, energy A²/2.
                    (p * 2.0 > 0.6 * energy).then_some(best)
                })
                .collect();
            let kind = tones.and_then(|t| CueKind::ALL.into_iter().find(|k| earcon(*k) == t.as_slice()));
            Heard { start_s, kind }
        })
        .collect()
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

/// Plays sounds through an audio player command (`aplay -q`, `paplay`)
/// that reads a WAV from its standard input, on a worker thread so that a
/// slow device never holds up the dataflow. Earcons play whole, in order;
/// a phrase is skipped or stopped when a newer sound is waiting.
pub struct Player {
    tx: std::sync::mpsc::Sender<(bool, Vec<i16>)>,
    errors: std::sync::mpsc::Receiver<FeedbackError>,
}

impl Player {
    pub fn spawn(command: &str) -> Result<Self, FeedbackError> {
        let words: Vec<String> = command.split_whitespace().map(String::from).collect();
        let Some((program, args)) = words.split_first() else { return Err(FeedbackError::NoPlayer) };
        let (program, args) = (program.clone(), args.to_vec());
        // (is a phrase, samples)
        let (tx, rx) = std::sync::mpsc::channel::<(bool, Vec<i16>)>();
        let (etx, errors) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            let mut queue = std::collections::VecDeque::new();
            loop {
                if queue.is_empty() {
                    match rx.recv() {
                        Ok(item) => queue.push_back(item),
                        Err(_) => return,
                    }
                }
                queue.extend(rx.try_iter());
                let Some((is_phrase, samples)) = queue.pop_front() else { continue };
                if is_phrase && !queue.is_empty() {
                    continue;
                }
                let player = |why: String| FeedbackError::Player { program: program.clone(), why };
                let r = (|| -> Result<(), FeedbackError> {
                    let mut child = Command::new(&program).args(&args).stdin(Stdio::piped()).stdout(Stdio::null()).stderr(Stdio::null()).spawn().map_err(|e| player(e.to_string()))?;
                    let wav = wav_bytes(&samples)?;
                    let mut stdin = child.stdin.take().ok_or_else(|| player("no stdin".into()))?;
                    // A player reads at the device's pace: write from a thread.
                    let writer = std::thread::spawn(move || stdin.write_all(&wav));
                    loop {
                        if let Some(status) = child.try_wait().map_err(|e| player(e.to_string()))? {
                            let _ = writer.join();
                            return if status.success() { Ok(()) } else { Err(player(status.to_string())) };
                        }
                        queue.extend(rx.try_iter());
                        if is_phrase && !queue.is_empty() {
                            let _ = child.kill();
                            let _ = child.wait();
                            let _ = writer.join();
                            return Ok(());
                        }
                        std::thread::sleep(std::time::Duration::from_millis(5));
                    }
                })();
                if let Err(e) = r {
                    let _ = etx.send(e);
                }
            }
        });
        Ok(Self { tx, errors })
    }

    /// Queues a sound; errors of earlier sounds come back here.
    pub fn play(&self, sound: &Sound) -> Result<(), FeedbackError> {
        if let Ok(e) = self.errors.try_recv() {
            return Err(e);
        }
        let gone = |_| FeedbackError::PlayerGone;
        self.tx.send((false, sound.earcon.clone())).map_err(gone)?;
        if !sound.phrase.is_empty() {
            let mut p = vec![0; sound.phrase_offset()];
            p.extend_from_slice(&sound.phrase);
            self.tx.send((true, p)).map_err(gone)?;
        }
        Ok(())
    }
}

/// A complete in-memory WAV of `samples`.
pub fn wav_bytes(samples: &[i16]) -> Result<Vec<u8>, FeedbackError> {
    let encode = |e: hound::Error| FeedbackError::Encode(e.to_string());
    let mut buf = std::io::Cursor::new(Vec::new());
    let mut w = hound::WavWriter::new(&mut buf, wav_spec()).map_err(encode)?;
    for &s in samples {
        w.write_sample(s).map_err(encode)?;
    }
    w.finalize().map_err(encode)?;
    Ok(buf.into_inner())
}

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
        let at = crate::pupil::clock::host_now().max(now);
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

    pub fn finish(self) -> Result<(), FeedbackError> {
        let _ = std::fs::remove_file(&self.scratch);
        match self.sink {
            Sink::Wav(t) => t.finish(),
            _ => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests;
