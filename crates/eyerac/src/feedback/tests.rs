use super::*;

fn cue(kind: CueKind, text: &str, t: f64) -> Cue {
    Cue { kind, task: "drink".into(), text: text.into(), selection_id: 3, timestamp: t }
}

fn earcon_only(kind: CueKind) -> Sound {
    Sound { earcon: synthesize(kind), phrase: Vec::new() }
}

fn scratch(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("eyerac-feedback-{}-{name}", std::process::id()))
}

#[test]
fn every_cue_has_its_own_earcon_and_is_heard_back_as_itself() {
    for (i, a) in CueKind::ALL.iter().enumerate() {
        for b in &CueKind::ALL[i + 1..] {
            assert_ne!(earcon(*a), earcon(*b), "{a:?} and {b:?} sound alike");
        }
        assert!(earcon(*a).iter().all(|f| TONES.contains(f)));
        let heard = identify(&synthesize(*a));
        assert_eq!(heard, vec![Heard { start_s: 0.0, kind: Some(*a) }], "{a:?}");
    }
    // Noise or a tone that is not an earcon's is not taken for a cue.
    let noise: Vec<i16> = (0..ms(TONE_MS)).map(|i| ((i * 7919 % 2000) as i16 - 1000) * 8).collect();
    assert_eq!(identify(&noise)[0].kind, None);
    assert!(identify(&vec![0; 10_000]).is_empty(), "silence is nothing");
}

#[test]
fn the_timeline_places_cues_when_they_came_and_never_overlaps_them() {
    let path = scratch("timeline.wav");
    let mut t = Timeline::create(&path, 100.0).unwrap();
    let cues = [cue(CueKind::Selected, "drink", 100.5), cue(CueKind::Sent, "drink — sent", 101.5), cue(CueKind::RobotDone, "succeeded", 101.55)];
    let mut played = Vec::new();
    for c in &cues {
        // Arrived 20 ms after it was emitted.
        played.push(t.place(c, &earcon_only(c.kind), c.timestamp + 0.02).unwrap());
    }
    t.finish().unwrap();
    let heard = identify(&read_wav(&path).unwrap());
    assert_eq!(heard.iter().map(|h| h.kind.unwrap()).collect::<Vec<_>>(), vec![CueKind::Selected, CueKind::Sent, CueKind::RobotDone]);
    assert!((heard[0].start_s - 0.52).abs() < 0.01 && (heard[1].start_s - 1.52).abs() < 0.01, "{heard:?}");
    // The third came while the second still sounded: queued after it.
    let sent_end = played[1].start_s + played[1].duration_s;
    assert!((played[2].start_s - (sent_end + CUE_GAP_MS as f64 / 1e3)).abs() < 1e-3, "{played:?}");
    assert!((played[0].latency_ms - 20.0).abs() < 1.0 && played[2].latency_ms > 100.0, "{played:?}");
    // The log says the same.
    let log: Vec<Played> = std::fs::read_to_string(log_path(&path)).unwrap().lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    assert_eq!(log.len(), played.len());
    for (l, p) in log.iter().zip(&played) {
        assert!(l.kind == p.kind && l.text == p.text && (l.start_s - p.start_s).abs() < 1e-9 && (l.latency_ms - p.latency_ms).abs() < 1e-6, "{l:?} vs {p:?}");
    }
    let _ = std::fs::remove_file(&path);
    let _ = std::fs::remove_file(log_path(&path));
}

#[test]
fn the_recording_is_valid_after_every_cue() {
    // A node killed mid-run still leaves a readable file.
    let path = scratch("partial.wav");
    let mut t = Timeline::create(&path, 0.0).unwrap();
    t.place(&cue(CueKind::Rejected, "no matching object, look again", 0.1), &earcon_only(CueKind::Rejected), 0.1).unwrap();
    let heard = identify(&read_wav(&path).unwrap());
    assert_eq!(heard.len(), 1);
    assert_eq!(heard[0].kind, Some(CueKind::Rejected));
    drop(t);
    let _ = std::fs::remove_file(&path);
    let _ = std::fs::remove_file(log_path(&path));
}

#[test]
fn phrases_leave_out_the_technical_reason() {
    assert_eq!(phrase(&cue(CueKind::Rejected, "no matching object, look again (best box has 3 inliers)", 0.0)), "no matching object, look again");
    assert_eq!(phrase(&cue(CueKind::Sent, "drink — sent", 0.0)), "drink , sent");
}

fn espeak() -> Speech {
    // espeak-ng is installed by scripts/setup.
    Speech { engine: "espeak-ng".into(), voice: "en".into(), rate: 170 }
}

#[test]
fn spoken_phrases_follow_the_earcon() {
    let tmp = scratch("say.wav");
    let c = cue(CueKind::Selected, "drink", 0.0);
    let (sound, problem) = Sound::of(&c, Some((&espeak(), &tmp)));
    assert!(problem.is_none(), "{problem:?}");
    assert_eq!(sound.earcon, synthesize(CueKind::Selected));
    assert!(sound.phrase.len() > ms(200), "a spoken word is longer than 200 ms");
    let heard = identify(&sound.phrase);
    assert!(!heard.is_empty() && heard.iter().all(|h| h.kind.is_none()), "speech is not taken for an earcon: {heard:?}");
    // An engine that does not exist: the earcon alone, and the reason.
    let none = Speech { engine: "no-such-tts-engine".into(), ..espeak() };
    let (sound, problem) = Sound::of(&c, Some((&none, &tmp)));
    assert!(sound.phrase.is_empty() && sound.earcon == synthesize(CueKind::Selected));
    assert!(matches!(problem, Some(FeedbackError::Speech { engine, .. }) if engine == "no-such-tts-engine"));
    let _ = std::fs::remove_file(&tmp);
}

#[test]
fn a_phrase_gives_way_to_the_next_cue_but_an_earcon_never_does() {
    let path = scratch("cut.wav");
    let tmp = scratch("cut-say.wav");
    let mut t = Timeline::create(&path, 0.0).unwrap();
    let first = cue(CueKind::Selected, "drink", 1.0);
    let (sound, _) = Sound::of(&first, Some((&espeak(), &tmp)));
    assert!(sound.duration_s() > 0.6, "{}", sound.duration_s());
    t.place(&first, &sound, 1.0).unwrap();
    // "sent" 0.4 s later: mid-phrase. Heard on time, the phrase cut before it.
    let sent = cue(CueKind::Sent, "drink — sent", 1.4);
    let p = t.place(&sent, &earcon_only(CueKind::Sent), 1.4).unwrap();
    assert!((p.start_s - 1.4).abs() < 1e-3 && p.latency_ms.abs() < 1.0, "{p:?}");
    assert_eq!(t.cut_phrases, 1);
    // The last phrase is kept whole.
    let done = cue(CueKind::RobotDone, "succeeded", 3.0);
    let (sound, _) = Sound::of(&done, Some((&espeak(), &tmp)));
    t.place(&done, &sound, 3.0).unwrap();
    t.finish().unwrap();
    let samples = read_wav(&path).unwrap();
    let kinds: Vec<(CueKind, f64)> = identify(&samples).iter().filter_map(|h| h.kind.map(|k| (k, h.start_s))).collect();
    assert_eq!(kinds.iter().map(|k| k.0).collect::<Vec<_>>(), vec![CueKind::Selected, CueKind::Sent, CueKind::RobotDone]);
    assert!((kinds[1].1 - 1.4).abs() < 0.01, "{kinds:?}");
    assert!(samples.len() >= ms(3000) + sound.earcon.len() + sound.phrase.len());
    for f in [path.clone(), log_path(&path), tmp] {
        let _ = std::fs::remove_file(f);
    }
}

#[test]
fn a_player_command_gets_a_whole_wav() {
    // `cat` into a file stands in for an audio device.
    let out = scratch("player.wav");
    let script = scratch("player.sh");
    std::fs::write(&script, format!("#!/bin/sh\ncat > {}\n", out.display())).unwrap();
    std::process::Command::new("chmod").arg("+x").arg(&script).status().unwrap();
    let p = Player::spawn(script.to_str().unwrap()).unwrap();
    p.play(&earcon_only(CueKind::Sent)).unwrap();
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(5);
    while read_wav(&out).map_or(true, |s| s.len() < synthesize(CueKind::Sent).len()) && std::time::Instant::now() < deadline {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    assert_eq!(identify(&read_wav(&out).unwrap())[0].kind, Some(CueKind::Sent));
    let missing = Player::spawn("no-such-player").unwrap();
    missing.play(&earcon_only(CueKind::Sent)).unwrap();
    std::thread::sleep(std::time::Duration::from_millis(200));
    assert!(matches!(missing.play(&earcon_only(CueKind::Sent)), Err(FeedbackError::Player { program, .. }) if program == "no-such-player"));
    for f in [out, script] {
        let _ = std::fs::remove_file(f);
    }
}

#[test]
fn the_feedback_component_records_each_cue_and_closes_the_recording_at_the_end() {
    use crate::component::Component;
    let path = scratch("component.wav");
    let now = crate::clock::host_now();
    let mut f = Feedback::new(Sink::Wav(Timeline::create(&path, now).unwrap()), None);
    let r = f.on_input("cue", cue(CueKind::Selected, "drink", now).to_arrow().as_ref(), now).unwrap();
    assert_eq!(r.events, [("played-selected".to_string(), 1)]);
    assert!(r.sent.is_empty() && r.log[0].starts_with("selected \"drink\" (selection 3)"), "{:?}", r.log);
    // Another message where a cue belongs, and an input it does not declare.
    let wrong = f.on_input("cue", crate::schema::Heartbeat::default().to_arrow().as_ref(), now).unwrap_err();
    assert!(wrong.kind == "bad-input" && wrong.why.starts_with("cue: "), "{wrong:?}");
    assert_eq!(f.on_input("tick", cue(CueKind::Sent, "x", now).to_arrow().as_ref(), now).unwrap_err().kind, "bad-input");
    // The end: the latencies said, the recording written and heard back.
    let end = f.finish().unwrap();
    assert!(end.log[0].starts_with("cue → sound start p50") && end.log[0].ends_with("over 1 cues"), "{:?}", end.log);
    let heard = identify(&read_wav(&path).unwrap());
    assert_eq!(heard.iter().map(|h| h.kind).collect::<Vec<_>>(), [Some(CueKind::Selected)]);
    let _ = std::fs::remove_file(&path);
}
