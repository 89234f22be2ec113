//! dora node: feedback to the user. Input `cue` (eyerac/v1/Cue, from the
//! gaze cursor); each cue plays its earcon and, with a text-to-speech
//! engine, its phrase. No outputs. Logic and settings (declared there: this
//! node's flags and the README's table) in `eyerac::feedback`.

use eyerac::clock::host_now;
use eyerac::feedback::Feedback;

fn main() -> eyre::Result<()> {
    let about = "Earcons and spoken phrases for the gaze cursor's cues";
    let given = eyerac_node::args::from_process(env!("CARGO_PKG_NAME"), about, &Feedback::settings());
    let (feedback, lines) = Feedback::from_settings(given, host_now())?;
    for line in lines {
        eprintln!("feedback: {line}");
    }
    eyerac_node::run(feedback)
}
