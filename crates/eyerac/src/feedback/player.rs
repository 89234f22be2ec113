//! Sounds played through an audio player command.

use std::io::Write;
use std::process::{Command, Stdio};

use super::*;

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
