//! The feedback component from its settings (`FEEDBACK_*`,
//! nodes/feedback's README table): where sounds go, and which speech.

use std::path::{Path, PathBuf};

use super::{Feedback, FeedbackError, Player, Sink, Speech, Timeline};
use crate::settings::{Declared, SettingError, Settings};

/// What the settings ask for, before anything is opened.
struct Asked {
    audio: &'static str,
    player: String,
    wav: PathBuf,
    speech: String,
    voice: String,
    rate: u32,
}

fn read(s: &Settings) -> Result<Asked, SettingError> {
    Ok(Asked {
        audio: s.choice("FEEDBACK_AUDIO", "auto", &["auto", "player", "wav", "none"], "`auto`: the player where an audio device and the player exist, else the WAV")?,
        player: s.text("FEEDBACK_PLAYER", "aplay -q", "the player command, reading a WAV on its standard input"),
        wav: s.text("FEEDBACK_WAV", "out/feedback.wav", "where the WAV backend records (and `<file>.jsonl`, what it played)").into(),
        speech: s.text("FEEDBACK_SPEECH", "espeak-ng", "the text-to-speech engine (espeak-ng's command line), or `off`: earcons only"),
        voice: s.text("FEEDBACK_VOICE", "en", "the engine's voice"),
        rate: s.integer("FEEDBACK_RATE", 170u32, "words per minute")?,
    })
}

fn on_path(program: &str) -> bool {
    std::env::var_os("PATH").is_some_and(|p| std::env::split_paths(&p).any(|d| d.join(program).is_file()))
}

fn found(program: &str) -> bool {
    on_path(program) || Path::new(program).is_file()
}

impl Feedback {
    /// The settings it reads.
    pub fn settings() -> Vec<Declared> {
        crate::settings::declared_by(read)
    }

    /// From its settings, the WAV's clock starting at `now`, with the lines
    /// to log (what plays, and a missing speech engine: said once at start;
    /// the earcons still play). A player asked for but missing is an error
    /// at start, not silence at the first cue.
    pub fn from_settings(get: impl Fn(&str) -> Option<String>, now: f64) -> Result<(Self, Vec<String>), FeedbackError> {
        let a = read(&Settings::new(get))?;
        let player_program = a.player.split_whitespace().next().unwrap_or("");
        let audio = match a.audio {
            "auto" if on_path(player_program) && Path::new("/dev/snd").exists() => "player",
            "auto" => "wav",
            other => other,
        };
        let (sink, target) = match audio {
            "player" if !found(player_program) => {
                return Err(FeedbackError::Player { program: player_program.into(), why: "not found (install alsa-utils, or set FEEDBACK_PLAYER)".into() });
            }
            "player" => (Sink::Player(Player::spawn(&a.player)?), format!("player {:?}", a.player)),
            "wav" => {
                if let Some(dir) = a.wav.parent().filter(|d| !d.as_os_str().is_empty()) {
                    std::fs::create_dir_all(dir).map_err(|e| FeedbackError::Io { path: dir.into(), source: e })?;
                }
                (Sink::Wav(Timeline::create(&a.wav, now)?), format!("recording {}", a.wav.display()))
            }
            _ => (Sink::Silent, "no audio".into()),
        };
        let mut lines = Vec::new();
        let speech = match a.speech.as_str() {
            "off" | "" => None,
            engine if !found(engine) => {
                lines.push(format!("text-to-speech engine {engine:?} not found: earcons only"));
                None
            }
            engine => Some(Speech { engine: engine.into(), voice: a.voice, rate: a.rate }),
        };
        lines.push(format!("{target}, speech {}", speech.as_ref().map_or("off".to_string(), |s| format!("{} ({})", s.engine, s.voice))));
        Ok((Self::new(sink, speech), lines))
    }
}
