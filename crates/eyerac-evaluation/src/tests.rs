use std::path::PathBuf;

use super::*;
use eyerac::schema::{BoundingBox, FrameRef, Image};
use eyerac_sim::scene::truth::{GazeTruth, PictogramTruth};

fn su(name: &str) -> Scenario {
    let repo = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..").canonicalize().unwrap();
    Scenario::load(&repo.join(format!("scenarios/{name}.yml")), &repo).unwrap()
}

const CLOCKS: Clocks = Clocks { user_fps: 10.0, robot_fps: 10.0 };
const DRINK_CARD: [u32; 4] = [600, 300, 40, 40];
const PICK_CARD: [u32; 4] = [800, 320, 40, 40];

/// A user frame whose gaze script looks at `intended`, with the cards of
/// cup-1 (drink) and bottle-1 (pick).
fn user_truth(intended: &str) -> impl FnMut(u64, f64) -> Result<FrameTruth, EvalError> {
    let intended = intended.to_string();
    move |index, t| {
        let card = |object_id: &str, task: &str, b| PictogramTruth {
            object_id: object_id.into(),
            task: task.into(),
            class_id: 0,
            bbox: Some(b),
            corners_px: None,
            visible_fraction: 1.0,
            fully_in_view: true,
        };
        Ok(FrameTruth {
            camera: "world".into(),
            frame_index: index,
            t,
            width: 1280,
            height: 720,
            objects: Vec::new(),
            pictograms: vec![card("cup-1", "drink", DRINK_CARD), card("bottle-1", "pick", PICK_CARD)],
            gaze: Some(GazeTruth { norm: [0.5, 0.5], intended: intended.clone(), on: None }),
        })
    }
}

fn f4(b: [u32; 4]) -> [f32; 4] {
    b.map(|v| v as f32)
}

fn robot_box(s: &Scenario, id: &str) -> ([f32; 4], [f64; 3]) {
    let o = s.robot_truth(0, 0.0).objects.into_iter().find(|o| o.id == id).unwrap();
    (f4(o.bbox.unwrap()), o.position)
}

fn selection(id: u64, card: [u32; 4], dwell_end: f64) -> Record {
    Record::Selection { rx: dwell_end + 0.040, selection_id: id, task: "drink".into(), frame_index: 55, pictogram: f4(card), dwell_end_host: dwell_end }
}

fn matched(id: u64, b: Option<[f32; 4]>, reason: &str, rx: f64) -> Record {
    Record::Match { rx, selection_id: id, role: "primary".into(), object: b, reason: reason.into(), robot_frame_index: 30, robot_frame_host: 0.0, inliers: 12, method: "comparative".into() }
}

fn goal(id: u64, p: [f64; 3], rx: f64) -> Record {
    Record::Goal { rx, selection_id: id, task: "drink".into(), position: p }
}

fn status(id: u64, st: &str, rx: f64) -> Record {
    Record::Status { rx, goal_id: eyerac::schema::goal_id_for(id), status: st.into(), message: String::new(), at: rx }
}

#[test]
fn a_look_sent_to_its_object_is_correct_with_its_error_and_latencies() {
    let s = su("su1");
    let (cup, at) = robot_box(&s, "cup-1");
    let records = vec![
        selection(1, [602, 301, 40, 40], 100.0),
        matched(1, Some(cup), "", 100.150),
        goal(1, [at[0] + 0.003, at[1] - 0.004, at[2]], 100.180),
        status(1, "accepted", 100.2),
        status(1, "succeeded", 103.0),
    ];
    let o = score(&s, &records, CLOCKS, user_truth("pictogram:cup-1")).unwrap();
    assert_eq!(o.len(), 1);
    let o = &o[0];
    assert_eq!((o.intended.as_deref(), o.selected.as_deref(), o.matched.as_deref()), (Some("cup-1"), Some("cup-1"), Some("cup-1")));
    assert!(o.sent && o.correct, "{o:?}");
    assert!((o.error_mm.unwrap() - 5.0).abs() < 1e-6, "{o:?}");
    assert_eq!(o.final_status, "succeeded");
    assert!((o.selection_ms - 40.0).abs() < 1e-6 && (o.match_ms.unwrap() - 110.0).abs() < 1e-6 && (o.goal_ms.unwrap() - 30.0).abs() < 1e-6);
    assert!((o.total_ms.unwrap() - 180.0).abs() < 1e-6);
    assert!((o.t - 5.5).abs() < 1e-9, "frame 55 at 10 Hz");
}

#[test]
fn a_send_to_another_object_or_for_a_pictogram_not_meant_is_false() {
    let s = su("su1");
    let (bottle, at) = robot_box(&s, "bottle-1");
    let (cup, cup_at) = robot_box(&s, "cup-1");
    // Looked at the cup's card, the robot's box is the bottle.
    let wrong_object = vec![selection(1, DRINK_CARD, 10.0), matched(1, Some(bottle), "", 10.1), goal(1, at, 10.2)];
    let o = score(&s, &wrong_object, CLOCKS, user_truth("pictogram:cup-1")).unwrap();
    assert!(o[0].sent && !o[0].correct && o[0].matched.as_deref() == Some("bottle-1"), "{:?}", o[0]);
    // The user meant the bottle; the cursor selected the cup's card, and the cup was sent.
    let wrong_card = vec![selection(2, DRINK_CARD, 10.0), matched(2, Some(cup), "", 10.1), goal(2, cup_at, 10.2)];
    let o = score(&s, &wrong_card, CLOCKS, user_truth("pictogram:bottle-1")).unwrap();
    assert!(o[0].sent && !o[0].correct && o[0].selected.as_deref() == Some("cup-1"), "{:?}", o[0]);
    // A box on no object at all.
    let nowhere = vec![selection(3, DRINK_CARD, 10.0), matched(3, Some([0.0, 0.0, 5.0, 5.0]), "", 10.1), goal(3, cup_at, 10.2)];
    let o = score(&s, &nowhere, CLOCKS, user_truth("pictogram:cup-1")).unwrap();
    assert!(o[0].sent && !o[0].correct && o[0].matched.as_deref() == Some("(no object)") && o[0].error_mm.is_none(), "{:?}", o[0]);
    let sum = CaseSummary::of("SU1", &o);
    assert_eq!((sum.sent, sum.correct, sum.false_sends), (1, 0, 1));
}

#[test]
fn a_loose_box_on_part_of_the_object_counts_where_the_goal_is_on_it() {
    let s = su("su1");
    let (cup, at) = robot_box(&s, "cup-1");
    // A box twice the cup's height, reaching above it: IoU under a half.
    let loose = [cup[0], cup[1] - cup[3] * 1.2, cup[2], cup[3] * 2.2];
    let sent_to = |p: [f64; 3]| {
        let r = vec![selection(1, DRINK_CARD, 10.0), matched(1, Some(loose), "", 10.1), goal(1, p, 10.2)];
        score(&s, &r, CLOCKS, user_truth("pictogram:cup-1")).unwrap().remove(0)
    };
    // The goal 1 cm from the cup's centre: the robot was sent to the cup.
    let o = sent_to([at[0] + 0.01, at[1], at[2]]);
    assert!(o.sent && o.correct && o.matched.as_deref() == Some("cup-1"), "{o:?}");
    assert!((o.error_mm.unwrap() - 10.0).abs() < 1e-6, "{o:?}");
    // 8 cm off: on no object, false.
    let o = sent_to([at[0] + 0.08, at[1], at[2]]);
    assert!(o.sent && !o.correct && o.matched.as_deref() == Some(NO_OBJECT), "{o:?}");
}

#[test]
fn the_same_ids_in_another_scene_are_never_correct() {
    // SU3.1: the robot's table is another scene; an id equal to the user's is another object.
    let s = su("su3-1");
    let robot = s.robot_truth(0, 0.0);
    let o = robot.objects.iter().find(|o| o.bbox.is_some()).unwrap();
    let records = vec![selection(1, DRINK_CARD, 10.0), matched(1, Some(f4(o.bbox.unwrap())), "", 10.1), goal(1, o.position, 10.2)];
    let out = score(&s, &records, CLOCKS, user_truth(&format!("pictogram:{}", "cup-1"))).unwrap();
    assert!(out[0].sent && !out[0].correct, "{:?}", out[0]);
}

#[test]
fn rejections_and_unanswered_selections_are_not_sent_and_counted_by_kind() {
    let s = su("su1");
    let records = vec![
        selection(1, DRINK_CARD, 10.0),
        matched(1, None, "too few inliers: 5 < 6", 10.1),
        selection(2, PICK_CARD, 20.0),
        matched(2, None, "too few inliers: 3 < 6", 20.1),
        selection(3, DRINK_CARD, 30.0),
    ];
    let o = score(&s, &records, CLOCKS, user_truth("pictogram:cup-1")).unwrap();
    assert_eq!(o.len(), 3);
    assert!(o.iter().all(|o| !o.sent && !o.correct && o.matched.is_none() && o.total_ms.is_none()));
    assert!(o[2].match_ms.is_none() && o[2].rejection.is_empty());
    let sum = CaseSummary::of("SU1", &o);
    assert_eq!((sum.measurements, sum.sent, sum.false_sends, sum.matched), (3, 0, 0, 0));
    assert_eq!(sum.rejections.get("too few inliers"), Some(&2));
    assert_eq!(rejection_kind("best box has 8 matches, 5 inliers, 1 off the pictogram (need 5, 6, 0)"), "best box has n matches, n inliers, n off the pictogram");
    assert_eq!(rejection_kind("no robot box of class [\"x\"]; in the wild: 3 matches in the whole image"), "no robot box of class [\"x\"]; in the wild: n matches in the whole image");
    assert!(sum.success_rate().is_nan() && sum.sent_rate() == 0.0);
    assert_eq!(sum.match_ms.n, 2);
    // Looks at the pick card counted for the cup here: the script says the cup was meant.
    assert_eq!(sum.per_object["cup-1"], (3, 0));
}

#[test]
fn records_come_from_the_messages_and_survive_a_json_line() {
    let sel = Selection {
        selection_id: 9,
        task: "pick".into(),
        pictogram: BoundingBox { x: 1.0, y: 2.0, width: 3.0, height: 4.0, confidence: 0.9, label: "pick".into() },
        cutout: Image { frame: FrameRef { frame_index: 77, ..FrameRef::default() }, ..Image::default() },
        dwell_end_host: 1234.5,
        ..Selection::default()
    };
    let r = Record::from_input("selection", sel.to_arrow().as_ref(), 1234.6).unwrap().unwrap();
    assert_eq!(r, Record::Selection { rx: 1234.6, selection_id: 9, task: "pick".into(), frame_index: 77, pictogram: [1.0, 2.0, 3.0, 4.0], dwell_end_host: 1234.5 });
    let line = serde_json::to_string(&r).unwrap();
    assert!(line.contains("\"kind\":\"selection\""), "{line}");
    assert_eq!(serde_json::from_str::<Record>(&line).unwrap(), r);
    let m = MatchResult { selection_id: 9, object: Err("no candidate".into()), ..MatchResult::default() };
    let r = Record::from_input("match_result", m.to_arrow().as_ref(), 1.0).unwrap().unwrap();
    assert!(matches!(r, Record::Match { object: None, ref reason, .. } if reason == "no candidate"), "{r:?}");
    assert_eq!(Record::from_input("world_image", sel.to_arrow().as_ref(), 1.0).unwrap(), None);
    // A message of another type on a decision input is an error, not a record.
    assert!(Record::from_input("goal", sel.to_arrow().as_ref(), 1.0).is_err());
}

#[test]
fn a_run_is_done_when_its_first_selections_are_answered() {
    let records = vec![
        selection(1, DRINK_CARD, 10.0),
        matched(1, None, "no candidate", 10.1),
        selection(2, PICK_CARD, 20.0),
        matched(2, Some([0.0, 0.0, 9.0, 9.0]), "", 20.1),
        goal(2, [0.5, 0.0, 0.1], 20.2),
        status(2, "executing", 20.3),
        selection(3, DRINK_CARD, 30.0),
    ];
    // 2 is matched and executing: not answered yet.
    assert_eq!(answered(&records, 2), (3, 1));
    let mut done = records.clone();
    done.push(status(2, "succeeded", 21.0));
    assert_eq!(answered(&done, 2), (3, 2));
    // A refusal by the localizer (aborted) answers as well.
    done.push(status(3, "aborted", 31.0));
    assert_eq!(answered(&done, 3), (3, 3));
    // Scoring the first two leaves selection 3 out, and keeps the answers.
    let first = first_selections(&done, 2);
    assert_eq!(first.iter().filter(|r| matches!(r, Record::Selection { .. })).count(), 2);
    assert_eq!(first.len(), done.len() - 1);
}

#[test]
fn a_matched_selection_the_localizer_refused_says_why_it_was_not_sent() {
    let s = su("su1");
    let robot = s.robot_truth(0, 0.0);
    let o = robot.objects.iter().find(|o| o.id == "cup-1").unwrap();
    let refused = Record::Status { rx: 10.2, goal_id: eyerac::schema::goal_id_for(1), status: "aborted".into(), message: "implausible-size: 0.41 m across".into(), at: 10.2 };
    let records = vec![selection(1, DRINK_CARD, 10.0), matched(1, Some(f4(o.bbox.unwrap())), "", 10.1), refused];
    let out = score(&s, &records, CLOCKS, user_truth("pictogram:cup-1")).unwrap();
    assert!(!out[0].sent && out[0].matched.as_deref() == Some("cup-1"), "{:?}", out[0]);
    assert_eq!(out[0].rejection, "matched, not sent: implausible-size: 0.41 m across");
    assert_eq!(rejection_kind(&out[0].rejection), "matched, not sent: implausible-size");
}

#[test]
fn natural_viewing_tells_an_intended_act_from_a_selection_made_by_just_looking() {
    use super::natural_viewing::{Intended, judge};
    let o = |id: u64, t: f64, obj: &str, sent: bool| Outcome {
        selection_id: id,
        task: "drink".into(),
        t,
        intended: None,
        selected: Some(obj.into()),
        matched: None,
        rejection: String::new(),
        sent,
        correct: false,
        error_mm: None,
        final_status: String::new(),
        selection_ms: 0.0,
        match_ms: None,
        goal_ms: None,
        total_ms: None,
    };
    let acts = vec![Intended { start_s: 10.0, object_id: "cup".into() }, Intended { start_s: 40.0, object_id: "cup".into() }, Intended { start_s: 80.0, object_id: "lamp".into() }];
    let outcomes = vec![
        o(1, 5.0, "cup", true),     // before the act: just looking, sent
        o(2, 11.2, "cup", true),    // the first act's
        o(3, 12.0, "cup", false),   // a second selection in the window: unintended
        o(4, 41.0, "bottle", true), // another card during the second act
        o(5, 41.5, "cup", true),    // the second act's, but sent too late
        o(6, 90.0, "lamp", false),  // after the third act's window
    ];
    let goals = std::collections::BTreeMap::from([(1, 5.5), (2, 11.9), (4, 41.6), (5, 45.5)]);
    let j = judge(&acts, &outcomes, &goals, 0.1);
    assert_eq!((j.intended, j.intended_made, j.intended_sent), (3, 2, 1));
    assert!((j.time_to_sent_s[0] - 1.9).abs() < 1e-9, "{:?}", j.time_to_sent_s);
    let ids: Vec<u64> = j.unintended.iter().map(|u| u.selection_id).collect();
    assert_eq!(ids, vec![1, 3, 4, 6]);
    assert_eq!(j.unintended_sends(), 2);
}
