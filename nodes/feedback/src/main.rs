//! dora node: feedback to the user. Input `cue` (eyerac/v1/Cue, from the
//! gaze cursor); each cue plays its earcon and, with a text-to-speech
//! engine, its phrase. No outputs. Logic in `eyerac::feedback` (its
//! `Component`); this file picks the audio sink and the speech engine.

use std::path::PathBuf;

use clap::{Parser, ValueEnum};
use eyerac::feedback::{Feedback, Player, Sink, Speech, Timeline};
use eyerac::pupil::clock::host_now;
use eyre::eyre;

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum Audio {
    /// The player when an audio device and the player exist, else the WAV.
    Auto,
    Player,
    Wav,
    None,
}

#[derive(Parser, Debug)]
#[command(version, about = "Earcons and spoken phrases for the gaze cursor's cues")]
struct Args {
    #[arg(long, env = "FEEDBACK_AUDIO", value_enum, default_value_t = Audio::Auto)]
    audio: Audio,
    /// Player command reading a WAV on its standard input.
    #[arg(long, env = "FEEDBACK_PLAYER", default_value = "aplay -q")]
    player: String,
    /// Where the WAV backend records (and `<file>.jsonl`, what it played).
    #[arg(long, env = "FEEDBACK_WAV", default_value = "out/feedback.wav")]
    wav: PathBuf,
    /// Text-to-speech engine (espeak-ng's command line), or `off`.
    #[arg(long, env = "FEEDBACK_SPEECH", default_value = "espeak-ng")]
    speech: String,
    #[arg(long, env = "FEEDBACK_VOICE", default_value = "en")]
    voice: String,
    /// Words per minute.
    #[arg(long, env = "FEEDBACK_RATE", default_value_t = 170)]
    rate: u32,
}

fn on_path(program: &str) -> bool {
    std::env::var_os("PATH").is_some_and(|p| std::env::split_paths(&p).any(|d| d.join(program).is_file()))
}

fn main() -> eyre::Result<()> {
    let args = Args::parse();
    let player_program = args.player.split_whitespace().next().unwrap_or("");
    let audio = match args.audio {
        Audio::Auto if on_path(player_program) && std::path::Path::new("/dev/snd").exists() => Audio::Player,
        Audio::Auto => Audio::Wav,
        a => a,
    };
    let sink = match audio {
        // Said at start, not at the first cue: a missing player means silence.
        Audio::Player if !on_path(player_program) && !std::path::Path::new(player_program).is_file() => {
            return Err(eyre!("FEEDBACK_AUDIO=player: player {player_program:?} not found (install alsa-utils, or set FEEDBACK_PLAYER)"));
        }
        Audio::Player => Sink::Player(Player::spawn(&args.player).map_err(|e| eyre!(e))?),
        Audio::Wav => {
            if let Some(dir) = args.wav.parent().filter(|d| !d.as_os_str().is_empty()) {
                std::fs::create_dir_all(dir).map_err(|e| eyre!("{}: {e}", dir.display()))?;
            }
            Sink::Wav(Timeline::create(&args.wav, host_now()).map_err(|e| eyre!(e))?)
        }
        Audio::None | Audio::Auto => Sink::Silent,
    };
    // A missing engine is said once at start; the earcons still play.
    let speech = match args.speech.as_str() {
        "off" | "" => None,
        engine if !on_path(engine) && !std::path::Path::new(engine).is_file() => {
            eprintln!("feedback: text-to-speech engine {engine:?} not found: earcons only");
            None
        }
        engine => Some(Speech { engine: engine.into(), voice: args.voice.clone(), rate: args.rate }),
    };
    let target = match audio {
        Audio::Player => format!("player {:?}", args.player),
        Audio::Wav => format!("recording {}", args.wav.display()),
        _ => "no audio".into(),
    };
    eprintln!("feedback: {target}, speech {}", speech.as_ref().map_or("off".to_string(), |s| format!("{} ({})", s.engine, s.voice)));
    eyerac_node::run(Feedback::new(sink, speech))
}
