# Test dataflow: mutated messages (eyerac_evaluation::fuzz) sent through
# dora to every typed input of the gaze cursor and matcher operators, the
# localizer, the OpenArm adapter and the reference arm, by one peer
# (tests/src/bin/fuzz_peer.rs). Every consumer must stay up and count
# what it dropped. Run by tests/fuzz_through_dora.rs. No types declared:
# the peer's outputs break the types they carry.
nodes:
  - id: fuzz-peer
    path: ../../target/release/eyerac-test-fuzz-peer
    env:
      FUZZ_OUTPUTS: "image:Image,depth:DepthImage,camera_info:CameraInfo,detections:Detections,fixation:Fixation,gaze:Gaze,selection:Selection,match_result:MatchResult,goal:TaskGoal,arm_state:ArmState,goal_status:GoalStatus,cancel:GoalCancel,heartbeat:Heartbeat"
    inputs:
      tick: dora/timer/millis/20
    outputs: [image, depth, camera_info, detections, fixation, gaze, selection, match_result, goal, arm_state, goal_status, cancel, heartbeat]

  - id: gaze-cursor
    env:
      EYERAC_CATALOG: ../../config/tasks.yml
    operators:
      - id: gaze-cursor
        shared-library: ../../target/release/eyerac_gaze_cursor
        inputs:
          world_image: { source: fuzz-peer/image, queue_size: 8, queue_policy: backpressure }
          pictograms: { source: fuzz-peer/detections, queue_size: 8, queue_policy: backpressure }
          fixation: { source: fuzz-peer/fixation, queue_size: 8, queue_policy: backpressure }
          gaze: { source: fuzz-peer/gaze, queue_size: 8, queue_policy: backpressure }
          robot_camera: { source: fuzz-peer/camera_info, queue_size: 8, queue_policy: backpressure }
          objects: { source: fuzz-peer/detections, queue_size: 8, queue_policy: backpressure }
          arm_state: { source: fuzz-peer/arm_state, queue_size: 8, queue_policy: backpressure }
          match_result: { source: fuzz-peer/match_result, queue_size: 8, queue_policy: backpressure }
          goal_status: { source: fuzz-peer/goal_status, queue_size: 8, queue_policy: backpressure }
          tick: dora/timer/millis/100
        outputs: [selection, cue, cancel, heartbeat, cutout_ahead]

  - id: matcher
    operators:
      - id: matcher
        shared-library: ../../target/release/eyerac_matcher
        inputs:
          selection: { source: fuzz-peer/selection, queue_size: 8, queue_policy: backpressure }
          cutout_ahead: { source: fuzz-peer/image, queue_size: 8, queue_policy: backpressure }
          color: { source: fuzz-peer/image, queue_size: 8, queue_policy: backpressure }
          detections: { source: fuzz-peer/detections, queue_size: 8, queue_policy: backpressure }
          tick: dora/timer/millis/100
        outputs: [match_result]

  - id: localizer
    path: ../../target/release/eyerac-localizer
    env:
      EYERAC_CATALOG: ../../config/tasks.yml
    inputs:
      match_result: { source: fuzz-peer/match_result, queue_size: 8, queue_policy: backpressure }
      depth: { source: fuzz-peer/depth, queue_size: 8, queue_policy: backpressure }
      camera_info: { source: fuzz-peer/camera_info, queue_size: 8, queue_policy: backpressure }
      goal_status: { source: fuzz-peer/goal_status, queue_size: 8, queue_policy: backpressure }
      arm_state: { source: fuzz-peer/arm_state, queue_size: 8, queue_policy: backpressure }
      tick: dora/timer/millis/200
    outputs: [goal, goal_status]

  - id: arm
    path: ../../target/release/eyerac-openarm-adapter
    env:
      OPENARM_BASE_FROM_ARM: "0.45,0.134,0.30,0,0,0"
    inputs:
      goal: { source: fuzz-peer/goal, queue_size: 8, queue_policy: backpressure }
      cancel: { source: fuzz-peer/cancel, queue_size: 8, queue_policy: backpressure }
      heartbeat: { source: fuzz-peer/heartbeat, queue_size: 8, queue_policy: backpressure }
      tick: dora/timer/millis/20
    outputs: [goal_status, arm_state, target_right]

  - id: robot-sim
    path: ../../target/release/eyerac-robot-sim
    args: --scenario ../../scenarios/su1.yml --speed-m-s 1.0 --task-s 0.5
    inputs:
      goal: { source: fuzz-peer/goal, queue_size: 8, queue_policy: backpressure }
      cancel: { source: fuzz-peer/cancel, queue_size: 8, queue_policy: backpressure }
      heartbeat: { source: fuzz-peer/heartbeat, queue_size: 8, queue_policy: backpressure }
      tick: dora/timer/millis/100
    outputs: [goal_status, arm_state]
