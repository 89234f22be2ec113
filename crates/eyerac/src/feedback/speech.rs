//! The spoken phrase after an earcon, from a local text-to-speech engine.

use std::path::Path;
use std::process::{Command, Stdio};

use super::*;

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
