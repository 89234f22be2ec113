use super::*;
use crate::schema::CANCEL_ALL;
use crate::transforms::pose_from;
use arrow_array::Float32Array;

/// The arm placed by SU1's table as the embedded default places it.
fn cfg() -> OpenArmConfig {
    OpenArmConfig { base_from_arm: pose_from([0.45, 0.134, 0.30], [0.0; 3]), task_s: 0.0, contract: Contract { heartbeat_timeout_s: None, ..Contract::default() }, ..OpenArmConfig::default() }
}

use crate::robot::test_goal as goal;

/// A stand-in for IK → MuJoCo → FK: each target moves the hand a bounded
/// step toward it (as `dora-openarm-ik --limit-velocity` does); no target,
/// no motion. Returns FK's pose in the arm frame.
struct Stack {
    hand_in_arm: Point3<f64>,
    step_m: f64,
}

impl Stack {
    fn new(cfg: &OpenArmConfig, hand_base: [f64; 3]) -> Self {
        Self { hand_in_arm: cfg.base_from_arm.inverse() * Point3::from(hand_base), step_m: 0.01 }
    }
    fn follow(&mut self, target: Option<[f32; 8]>) -> [f32; 8] {
        if let Some(t) = target {
            let d = Point3::new(t[0] as f64, t[1] as f64, t[2] as f64) - self.hand_in_arm;
            self.hand_in_arm += d * (self.step_m / d.norm().max(self.step_m));
        }
        let p = self.hand_in_arm;
        [p.x as f32, p.y as f32, p.z as f32, 1.0, 0.0, 0.0, 0.0, 0.0]
    }
}

/// Runs arm and stack at 50 Hz from `t0` for `seconds`; every status.
fn run(arm: &mut OpenArm, stack: &mut Stack, t0: f64, seconds: f64) -> Vec<GoalStatus> {
    let mut out = Vec::new();
    for k in 0..(seconds * 50.0) as usize {
        let now = t0 + k as f64 * 0.02;
        let t = arm.tick(now);
        out.extend(t.statuses);
        out.extend(arm.on_hand_pose(stack.follow(t.target), now + 0.01).unwrap());
    }
    out
}

fn started(arm: &mut OpenArm, stack: &mut Stack, now: f64) {
    let p = stack.follow(None);
    arm.on_hand_pose(p, now).unwrap();
}

#[test]
fn a_reachable_target_is_reached_within_tolerance_and_reported() {
    let c = cfg();
    let mut arm = OpenArm::new(c.clone());
    let mut stack = Stack::new(&c, [0.6, 0.0, 0.2]);
    started(&mut arm, &mut stack, 0.0);
    let s = arm.on_goal(&goal("selection-1", 0.56, 0.16, 0.05), 0.01);
    assert_eq!(s.iter().map(|s| s.status).collect::<Vec<_>>(), [GoalState::Accepted, GoalState::Executing]);
    assert_eq!(arm.state(0.01).unwrap().goal_id, "selection-1");
    let s = run(&mut arm, &mut stack, 0.02, 5.0);
    assert_eq!(s.len(), 1, "{s:?}");
    assert_eq!((s[0].goal_id.as_str(), s[0].status), ("selection-1", GoalState::Succeeded));
    assert!(s[0].message.starts_with("reached: hand"), "{}", s[0].message);
    let r = &arm.reached[0];
    assert!(r.error_m <= c.tolerance_m && (r.target_base_m[0] - 0.56).abs() < 1e-9, "{r:?}");
    // Done: nothing is commanded any more and the state names no goal.
    assert_eq!(arm.tick(6.0).target, None);
    assert_eq!(arm.state(6.0).unwrap().goal_id, "");
}

#[test]
fn the_target_sent_is_in_the_arms_frame_hand_down_and_turned_toward_it() {
    let c = cfg();
    let t = c.pose_target(Point3::new(0.56, 0.16, 0.05));
    // base (0.56, 0.16, 0.05) − arm origin (0.45, 0.134, 0.30).
    for (got, want) in t[..3].iter().zip([0.11, 0.026, -0.25]) {
        assert!((*got as f64 - want).abs() < 1e-6, "{t:?}");
    }
    // Yaw only, toward the target from the shoulder at y = −0.154.
    let yaw = (0.026f64 + 0.154).atan2(0.11);
    assert!((t[3] as f64 - (yaw / 2.0).cos()).abs() < 1e-6 && (t[6] as f64 - (yaw / 2.0).sin()).abs() < 1e-6 && t[4] == 0.0 && t[5] == 0.0, "{t:?}");
}

#[test]
fn an_out_of_reach_target_is_refused_as_unreachable_and_nothing_moves() {
    let c = cfg();
    let mut arm = OpenArm::new(c.clone());
    let mut stack = Stack::new(&c, [0.6, 0.0, 0.2]);
    started(&mut arm, &mut stack, 0.0);
    // SU1's book at (0.98, 0.34): 0.7 m from the shoulder.
    for (g, why) in [
        (goal("selection-2", 0.98, 0.34, 0.02), "beyond the arm's 0.42 m reach"),
        (goal("selection-3", 0.45, -0.02, 0.28), "inside the arm's own body"),
        (goal("selection-4", 0.5, 0.0, -0.1), "below the base"),
    ] {
        let s = arm.on_goal(&g, 0.1);
        assert_eq!(s.len(), 1);
        assert_eq!(s[0].status, GoalState::Aborted);
        assert!(s[0].message.starts_with("target: unreachable") && s[0].message.contains(why), "{}", s[0].message);
        assert_eq!(arm.tick(0.2).target, None);
    }
    // A second target out of reach refuses the whole goal.
    let mut fill = goal("selection-5", 0.56, 0.16, 0.05);
    fill.secondary_target = Some(goal("x", 0.98, 0.34, 0.02).target);
    let s = arm.on_goal(&fill, 0.3);
    assert!(s[0].message.starts_with("second target: unreachable"), "{}", s[0].message);
}

#[test]
fn cancel_stops_commanding_at_once_and_the_stop_is_timed_from_the_cancel_message() {
    let c = cfg();
    let mut arm = OpenArm::new(c.clone());
    let mut stack = Stack::new(&c, [0.6, 0.0, 0.2]);
    started(&mut arm, &mut stack, 0.0);
    arm.on_goal(&goal("selection-6", 0.56, 0.16, 0.05), 0.01);
    run(&mut arm, &mut stack, 0.02, 0.3);
    assert!(arm.state(0.3).unwrap().moving);
    // The cursor sent it at 0.31 s; it arrives at 0.33 s.
    let s = arm.on_cancel(&GoalCancel { goal_id: "selection-6".into(), reason: "stop pictogram".into(), timestamp: 0.31 }, 0.33);
    assert_eq!((s[0].goal_id.as_str(), s[0].status), ("selection-6", GoalState::Canceled));
    let after = run(&mut arm, &mut stack, 0.34, 0.2);
    assert!(after.is_empty(), "{after:?}");
    assert_eq!(arm.tick(0.6).target, None);
    // The last pose came at 0.31 s; the next, at 0.35 s, shows the hand
    // still over an interval wholly after the cancel.
    assert_eq!(arm.cancel_stops_s.len(), 1);
    assert!((arm.cancel_stops_s[0] - (0.35 - 0.31)).abs() < 1e-9, "{:?}", arm.cancel_stops_s);
    assert!(!arm.state(0.6).unwrap().moving);
    // Cancel-all with nothing running is answered, and measures nothing.
    let s = arm.on_cancel(&GoalCancel { goal_id: CANCEL_ALL.into(), reason: "stop".into(), timestamp: 0.7 }, 0.7);
    assert_eq!((s[0].goal_id.as_str(), s[0].message.as_str()), (CANCEL_ALL, "nothing running"));
    assert_eq!(arm.cancel_stops_s.len(), 1);
}

#[test]
fn a_running_goal_halts_without_heartbeat_and_stops_commanding() {
    let c = OpenArmConfig { contract: Contract::default(), ..cfg() };
    let mut arm = OpenArm::new(c.clone());
    let mut stack = Stack::new(&c, [0.6, 0.0, 0.2]);
    started(&mut arm, &mut stack, 0.0);
    arm.on_goal(&goal("selection-7", 0.56, 0.16, 0.05), 0.01);
    arm.on_heartbeat(&Heartbeat { goal_id: "selection-7".into(), timestamp: 0.1 }, 0.1);
    assert!(arm.tick(0.4).target.is_some());
    let t = arm.tick(0.5);
    assert_eq!(t.target, None);
    assert_eq!(t.statuses[0].status, GoalState::Aborted);
    assert!(t.statuses[0].message.starts_with("halted: no heartbeat"), "{}", t.statuses[0].message);
    assert_eq!(arm.gate().halted, 1);
}

#[test]
fn a_goal_not_reached_in_time_fails_and_the_arm_stops() {
    let c = OpenArmConfig { goal_timeout_s: 1.0, ..cfg() };
    let mut arm = OpenArm::new(c.clone());
    let mut stack = Stack::new(&c, [0.6, 0.0, 0.2]);
    // A stuck arm: its hand never moves.
    stack.step_m = 0.0;
    started(&mut arm, &mut stack, 0.0);
    arm.on_goal(&goal("selection-8", 0.56, 0.16, 0.05), 0.01);
    let s = run(&mut arm, &mut stack, 0.02, 1.5);
    assert_eq!(s.len(), 1);
    assert_eq!(s[0].status, GoalState::Aborted);
    assert!(s[0].message.starts_with("not reached: hand") && s[0].message.contains("after 1 s"), "{}", s[0].message);
    assert_eq!(arm.tick(2.0).target, None);
}

#[test]
fn an_arm_whose_hand_nobody_sees_refuses_goals_and_stops_when_forward_kinematics_goes_silent() {
    let c = cfg();
    let mut arm = OpenArm::new(c.clone());
    assert!(arm.state(0.0).is_none());
    let s = arm.on_goal(&goal("selection-9", 0.56, 0.16, 0.05), 0.0);
    assert_eq!(s.len(), 1);
    assert!(s[0].status == GoalState::Aborted && s[0].message.contains("no hand pose"), "{}", s[0].message);
    let mut stack = Stack::new(&c, [0.6, 0.0, 0.2]);
    started(&mut arm, &mut stack, 1.0);
    arm.on_goal(&goal("selection-10", 0.56, 0.16, 0.05), 1.0);
    assert!(arm.tick(1.3).target.is_some());
    // No pose since 1.0 s: at 1.6 s it is driven blind.
    let t = arm.tick(1.6);
    assert_eq!(t.target, None);
    assert!(t.statuses[0].status == GoalState::Aborted && t.statuses[0].message.starts_with("stopped: no hand pose"), "{:?}", t.statuses);
    arm.tick(3.0);
    assert_eq!(arm.stops_unconfirmed, 1);
}

#[test]
fn a_two_object_task_reaches_both_targets_in_order() {
    let c = cfg();
    let mut arm = OpenArm::new(c.clone());
    let mut stack = Stack::new(&c, [0.6, 0.0, 0.2]);
    started(&mut arm, &mut stack, 0.0);
    let mut fill = goal("selection-11", 0.66, -0.22, 0.1);
    fill.task = "fill-cup".into();
    fill.secondary_target = Some(goal("x", 0.56, 0.16, 0.05).target);
    arm.on_goal(&fill, 0.01);
    let s = run(&mut arm, &mut stack, 0.02, 10.0);
    assert_eq!(s.iter().map(|s| s.status).collect::<Vec<_>>(), [GoalState::Succeeded]);
    assert_eq!(arm.reached.iter().map(|r| r.target_base_m[0]).collect::<Vec<_>>(), [0.66, 0.56]);
}

#[test]
fn the_contracts_refusals_hold_for_the_openarm_adapter_too() {
    let c = cfg();
    let mut arm = OpenArm::new(c.clone());
    let mut stack = Stack::new(&c, [0.6, 0.0, 0.2]);
    started(&mut arm, &mut stack, 0.0);
    arm.on_cancel(&GoalCancel { goal_id: "selection-12".into(), reason: "stop".into(), timestamp: 0.0 }, 0.0);
    assert_eq!(arm.on_goal(&goal("selection-12", 0.56, 0.16, 0.05), 0.01)[0].message, "cancelled before it arrived");
    let late = TaskGoal { deadline_host: 0.0, ..goal("selection-13", 0.56, 0.16, 0.05) };
    assert!(arm.on_goal(&late, 0.01)[0].message.starts_with("expired"));
    arm.on_goal(&goal("selection-14", 0.56, 0.16, 0.05), 0.01);
    assert!(arm.on_goal(&goal("selection-15", 0.56, 0.16, 0.05), 0.02)[0].message.contains("busy with selection-14"));
    let outside =
        OpenArmConfig { contract: Contract { workspace: crate::workspace::Workspace::parse("0.6,1.0,-0.3,0.3,-0.05,0.4").unwrap(), heartbeat_timeout_s: None, ..Contract::default() }, ..cfg() };
    let mut arm = OpenArm::new(outside);
    started(&mut arm, &mut stack, 0.0);
    assert!(arm.on_goal(&goal("selection-16", 0.56, 0.16, 0.05), 0.01)[0].message.contains("workspace"));
}

#[test]
fn pose_messages_round_trip_and_malformed_ones_are_errors() {
    let p = [0.1, -0.2, 0.3, 1.0, 0.0, 0.0, 0.0, 0.5];
    assert_eq!(pose_from_arrow(pose_to_arrow(p).as_ref()).unwrap(), p);
    assert_eq!(pose_from_arrow(&Float32Array::from(p.to_vec())).unwrap(), p);
    assert!(pose_from_arrow(&Float32Array::from(vec![1.0; 7])).unwrap_err().to_string().contains("7 values"));
    assert!(matches!(pose_from_arrow(&arrow_array::Int32Array::from(vec![1; 8])), Err(SchemaError::WrongType { .. })));
    let mut arm = OpenArm::new(cfg());
    assert!(arm.on_hand_pose([f32::NAN; 8], 0.0).is_err());
    assert!(arm.on_hand_pose([0.0; 8], 0.0).unwrap_err().to_string().contains("zero quaternion"));
    assert!(arm.state(0.0).is_none());
}

#[test]
fn each_goal_takes_the_hand_through_the_ready_pose_first_no_faster_than_the_speed_limit() {
    let c = cfg();
    let ready_base = c.base_from_arm * Point3::from(READY_IN_ARM_M);
    let w = c.waypoints(&goal("selection-17", 0.56, 0.16, 0.05));
    assert_eq!(w.iter().map(|(what, _)| *what).collect::<Vec<_>>(), [READY_POSE, "target"]);
    let mut arm = OpenArm::new(c.clone());
    let mut stack = Stack::new(&c, [0.6, 0.0, 0.2]);
    started(&mut arm, &mut stack, 0.0);
    arm.on_goal(&goal("selection-17", 0.56, 0.16, 0.05), 0.01);
    let (mut closest, mut fastest_m_s) = (f64::INFINITY, 0.0f64);
    let mut before = stack.hand_in_arm;
    for k in 0..250 {
        let now = 0.02 + k as f64 * 0.02;
        let t = arm.tick(now);
        let p = stack.follow(t.target);
        closest = closest.min((c.base_from_arm * Point3::new(p[0] as f64, p[1] as f64, p[2] as f64) - ready_base).norm());
        fastest_m_s = fastest_m_s.max((stack.hand_in_arm - before).norm() / 0.02);
        before = stack.hand_in_arm;
        arm.on_hand_pose(p, now + 0.01).unwrap();
    }
    assert!(closest <= c.tolerance_m, "{closest}");
    // The stack could go 0.5 m/s; the adapter's targets hold it to 0.2.
    assert!(fastest_m_s <= c.max_speed_m_s + 1e-6 && fastest_m_s > 0.19, "{fastest_m_s}");
    // Only the goal's own target counts as reached.
    assert_eq!(arm.reached.len(), 1);
}

#[test]
fn at_the_target_the_task_runs_its_time_and_can_still_be_cancelled() {
    let c = OpenArmConfig { task_s: 3.0, ..cfg() };
    let mut arm = OpenArm::new(c.clone());
    let mut stack = Stack::new(&c, [0.6, 0.0, 0.2]);
    started(&mut arm, &mut stack, 0.0);
    arm.on_goal(&goal("selection-18", 0.56, 0.16, 0.05), 0.01);
    assert!(run(&mut arm, &mut stack, 0.02, 2.5).is_empty());
    // There (the record says so), holding: the goal runs, nothing is commanded.
    assert_eq!(arm.reached.len(), 1);
    assert_eq!(arm.tick(2.6).target, None);
    assert_eq!(arm.state(2.6).unwrap().goal_id, "selection-18");
    let s = arm.on_cancel(&GoalCancel { goal_id: "selection-18".into(), reason: "stop pictogram".into(), timestamp: 2.7 }, 2.7);
    assert_eq!(s[0].status, GoalState::Canceled);
    // Another goal holds its task time, then succeeds.
    arm.on_goal(&goal("selection-19", 0.66, -0.22, 0.1), 3.0);
    let s = run(&mut arm, &mut stack, 3.0, 8.0);
    assert_eq!(s.iter().map(|s| s.status).collect::<Vec<_>>(), [GoalState::Succeeded], "{s:?}");
    // 0.46 m at 0.2 m/s, then the 3 s task.
    assert!(s[0].timestamp > 3.0 + 2.0 + 3.0, "{s:?}");
}

#[test]
fn the_openarm_component_drives_the_stack_on_its_tick_and_a_cancel_through_it_stops_the_hand() {
    use crate::component::Component;
    use crate::schema::Message;
    let c = cfg();
    let mut arm = OpenArm::new(c.clone());
    let mut stack = Stack::new(&c, [0.6, 0.0, 0.2]);
    let statuses = |r: &crate::component::Reaction| -> Vec<(String, GoalState)> {
        r.sent.iter().filter(|(o, _)| *o == "goal_status").map(|(_, a)| GoalStatus::from_arrow(a.as_ref()).unwrap()).map(|s| (s.goal_id, s.status)).collect()
    };
    assert!(arm.on_input("hand_pose", pose_to_arrow(stack.follow(None)).as_ref(), 0.0).unwrap().sent.is_empty());
    let r = arm.on_input("goal", goal("selection-1", 0.56, 0.16, 0.05).to_arrow().as_ref(), 0.01).unwrap();
    assert_eq!(statuses(&r), [("selection-1".to_string(), GoalState::Accepted), ("selection-1".to_string(), GoalState::Executing)]);
    assert!(r.log[0].starts_with("selection-1 accepted"), "{:?}", r.log);
    // Each tick sends the IK a target and the arm's state.
    let tick = arm.on_input("tick", pose_to_arrow(stack.follow(None)).as_ref(), 0.02).unwrap();
    let outputs: Vec<&str> = tick.sent.iter().map(|(o, _)| *o).collect();
    assert_eq!(outputs, ["target_right", "arm_state"]);
    let target = pose_from_arrow(tick.sent[0].1.as_ref()).unwrap();
    arm.on_input("hand_pose", pose_to_arrow(stack.follow(Some(target))).as_ref(), 0.03).unwrap();
    // A cancel for this goal: canceled at once, and no target from then on.
    let cancel = GoalCancel { goal_id: "selection-1".into(), reason: "stop look".into(), timestamp: 0.04 };
    let r = arm.on_input("cancel", cancel.to_arrow().as_ref(), 0.04).unwrap();
    assert_eq!(statuses(&r), [("selection-1".to_string(), GoalState::Canceled)]);
    for k in 0..10 {
        let tick = arm.on_input("tick", pose_to_arrow(stack.follow(None)).as_ref(), 0.06 + k as f64 * 0.02).unwrap();
        assert!(tick.sent.iter().all(|(o, _)| *o != "target_right"), "a target after the cancel");
        arm.on_input("hand_pose", pose_to_arrow(stack.follow(None)).as_ref(), 0.07 + k as f64 * 0.02).unwrap();
    }
    // A malformed goal and an input it does not have: dropped, nothing moves.
    let bad = arm.on_input("goal", cancel.to_arrow().as_ref(), 0.3).unwrap_err();
    assert!(bad.kind == "bad-input" && bad.why.starts_with("goal: "), "{bad:?}");
    assert_eq!(arm.on_input("joint_state", cancel.to_arrow().as_ref(), 0.3).unwrap_err().kind, "bad-input");
    let end = arm.finish().unwrap();
    assert!(end.log.last().unwrap().contains("1 cancels"), "{:?}", end.log);
}

#[test]
fn every_setting_reaches_the_adapters_config_and_a_broken_rule_is_named() {
    let given = [
        ("OPENARM_BASE_FROM_ARM", "0.45,0.134,0.30,0,0,90"),
        ("OPENARM_MAX_REACH_M", "0.4"),
        ("OPENARM_TOLERANCE_M", "0.02"),
        ("OPENARM_MAX_SPEED_M_S", "0.1"),
        ("OPENARM_TASK_S", "7"),
        ("OPENARM_GOAL_TIMEOUT_S", "9"),
        ("ARM_HEARTBEAT_TIMEOUT_S", "0"),
    ];
    let cfg = OpenArmConfig::from_settings(|k| given.iter().find(|g| g.0 == k).map(|g| g.1.to_string())).unwrap();
    assert!((cfg.base_from_arm.translation.vector - nalgebra::Vector3::new(0.45, 0.134, 0.30)).norm() < 1e-12);
    assert!((cfg.base_from_arm.rotation.euler_angles().2 - std::f64::consts::FRAC_PI_2).abs() < 1e-9);
    assert_eq!((cfg.max_reach_m, cfg.tolerance_m, cfg.max_speed_m_s, cfg.task_s, cfg.goal_timeout_s), (0.4, 0.02, 0.1, 7.0, 9.0));
    assert_eq!(cfg.contract.heartbeat_timeout_s, None);
    assert_eq!(OpenArmConfig::from_settings(|_| None).unwrap(), OpenArmConfig::default(), "nothing set: the defaults");
    for (key, bad) in [("OPENARM_TASK_S", "-1"), ("OPENARM_MAX_SPEED_M_S", "0"), ("OPENARM_BASE_FROM_ARM", "1,2,3"), ("ARM_HEARTBEAT_TIMEOUT_S", "-1"), ("OPENARM_MAX_REACH_M", "0.05")] {
        let e = OpenArmConfig::from_settings(|k| (k == key).then(|| bad.to_string())).unwrap_err();
        assert_eq!(e.key, key, "{e}");
    }
}
