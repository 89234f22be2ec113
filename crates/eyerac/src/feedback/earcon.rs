//! The earcons: each cue's few well-separated tones, synthesized, and
//! read back from a recording ([`identify`]) so that tests can check what
//! would have been heard.

use super::*;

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
