# Test dataflow: the localizer and the reference robot nodes with the
# simulated robot camera on SU1, against a scripted matcher + gaze cursor
# (tests/src/bin/localizer_driver.rs). Run by tests/operators.rs.
strict_types: true
nodes:
  - id: robot-camera
    path: ../../target/release/eyerac-robot-camera-sim
    args: --scenario ../../scenarios/su1.yml --fps 10
    outputs: [color, depth, camera_info]
    output_types:
      color: eyerac/v1/Image
      depth: eyerac/v1/DepthImage
      camera_info: eyerac/v1/CameraInfo

  - id: driver
    path: ../../target/release/eyerac-test-localizer-driver
    env:
      DRIVER_SCENARIO: ../../scenarios/su1.yml
    inputs:
      tick: dora/timer/millis/100
      color: { source: robot-camera/color, queue_size: 1, queue_policy: drop_oldest }
      goal: { source: localizer/goal, queue_policy: backpressure }
      goal_status: { source: localizer/goal_status, queue_policy: backpressure }
    input_types:
      color: eyerac/v1/Image
      goal: eyerac/v1/TaskGoal
      goal_status: eyerac/v1/GoalStatus
    outputs: [match_result, cancel]
    output_types:
      match_result: eyerac/v1/MatchResult
      cancel: eyerac/v1/GoalCancel

  - id: localizer
    path: ../../target/release/eyerac-localizer
    env:
      EYERAC_CATALOG: ../../config/tasks.yml
    inputs:
      match_result: { source: driver/match_result, queue_policy: backpressure }
      depth: { source: robot-camera/depth, queue_size: 4, queue_policy: drop_oldest }
      camera_info: { source: robot-camera/camera_info, queue_size: 1, queue_policy: drop_oldest }
      goal_status: { source: robot/goal_status, queue_policy: backpressure }
      arm_state: { source: robot/arm_state, queue_size: 4, queue_policy: drop_oldest }
      tick: dora/timer/millis/200
    input_types:
      match_result: eyerac/v1/MatchResult
      depth: eyerac/v1/DepthImage
      camera_info: eyerac/v1/CameraInfo
      goal_status: eyerac/v1/GoalStatus
      arm_state: eyerac/v1/ArmState
    outputs: [goal, goal_status]
    output_types:
      goal: eyerac/v1/TaskGoal
      goal_status: eyerac/v1/GoalStatus

  - id: robot
    path: ../../target/release/eyerac-robot-sim
    # A test rig without a gaze cursor: no heartbeat to wait for.
    env: { ARM_HEARTBEAT_TIMEOUT_S: "0" }
    args: --scenario ../../scenarios/su1.yml --speed-m-s 1.0 --task-s 0.5
    inputs:
      goal: { source: localizer/goal, queue_policy: backpressure }
      cancel: { source: driver/cancel, queue_policy: backpressure }
      tick: dora/timer/millis/100
    input_types:
      goal: eyerac/v1/TaskGoal
      cancel: eyerac/v1/GoalCancel
    outputs: [goal_status, arm_state]
    output_types:
      goal_status: eyerac/v1/GoalStatus
      arm_state: eyerac/v1/ArmState

  # The live view, recording the decisions of this run (tests/operators.rs
  # reads the recording back).
  - id: live-view
    path: ../../nodes/live-view/live_view.py
    inputs:
      robot_color: { source: robot-camera/color, queue_size: 2, queue_policy: drop_oldest }
      robot_depth: { source: robot-camera/depth, queue_size: 2, queue_policy: drop_oldest }
      camera_info: { source: robot-camera/camera_info, queue_size: 2, queue_policy: drop_oldest }
      match_result: { source: driver/match_result, queue_policy: backpressure }
      goal: { source: localizer/goal, queue_policy: backpressure }
      goal_status: { source: localizer/goal_status, queue_policy: backpressure }
    input_types:
      robot_color: eyerac/v1/Image
      robot_depth: eyerac/v1/DepthImage
      camera_info: eyerac/v1/CameraInfo
      match_result: eyerac/v1/MatchResult
      goal: eyerac/v1/TaskGoal
      goal_status: eyerac/v1/GoalStatus
