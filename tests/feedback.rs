//! The feedback node's start-up errors: said at once, not at the first cue.

use std::process::Command;

use eyerac_system_tests::binary;

#[test]
fn a_missing_player_is_an_error_at_start() {
    let out = Command::new(binary("eyerac-feedback")).env("FEEDBACK_AUDIO", "player").env("FEEDBACK_PLAYER", "no-such-audio-player -q").output().unwrap();
    let text = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(!out.status.success() && text.contains("no-such-audio-player") && text.contains("not found"), "{text}");
}
