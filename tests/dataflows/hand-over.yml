# Test dataflow: the added hand-over task's example operator
# (operators/hand-over) on the goal path between the localizer and the
# reference arm, on the hand-over scenario, behind a scripted matcher +
# gaze cursor (tests/src/bin/hand_over_driver.rs). Run by
# tests/add_a_task.rs; paths are relative to this folder.
strict_types: true
nodes:
  - id: robot-camera
    path: ../../target/release/eyerac-robot-camera-sim
    args: --scenario ../../scenarios/hand-over.yml --fps 10
    outputs: [color, depth, camera_info]
    output_types:
      color: eyerac/v1/Image
      depth: eyerac/v1/DepthImage
      camera_info: eyerac/v1/CameraInfo

  - id: driver
    path: ../../target/release/eyerac-test-hand-over-driver
    env:
      DRIVER_SCENARIO: ../../scenarios/hand-over.yml
    inputs:
      tick: dora/timer/millis/100
      color: { source: robot-camera/color, queue_size: 1, queue_policy: drop_oldest }
      goal: { source: hand-over/hand-over/goal, queue_policy: backpressure }
      goal_status: { source: localizer/goal_status, queue_policy: backpressure }
    input_types:
      color: eyerac/v1/Image
      goal: eyerac/v1/TaskGoal
      goal_status: eyerac/v1/GoalStatus
    outputs: [match_result]
    output_types:
      match_result: eyerac/v1/MatchResult

  - id: localizer
    path: ../../target/release/eyerac-localizer
    env:
      EYERAC_CATALOG: ../../config/tasks.yml
    inputs:
      match_result: { source: driver/match_result, queue_policy: backpressure }
      depth: { source: robot-camera/depth, queue_size: 4, queue_policy: drop_oldest }
      camera_info: { source: robot-camera/camera_info, queue_size: 1, queue_policy: drop_oldest }
      # The task operator relays the arm's reports (and adds its refusals).
      goal_status: { source: hand-over/hand-over/goal_status, queue_policy: backpressure }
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

  # The new task's robot side: its goals become grasp-then-hand-over goals,
  # every other goal passes unchanged.
  - id: hand-over
    env:
      HANDOVER_X: "0.30"
      HANDOVER_Y: "0.25"
      HANDOVER_Z: "0.30"
    operators:
      - id: hand-over
        shared-library: ../../target/release/eyerac_hand_over
        inputs:
          goal: { source: localizer/goal, queue_policy: backpressure }
          goal_status: { source: robot/goal_status, queue_policy: backpressure }
        input_types:
          goal: eyerac/v1/TaskGoal
          goal_status: eyerac/v1/GoalStatus
        outputs: [goal, goal_status]
        output_types:
          goal: eyerac/v1/TaskGoal
          goal_status: eyerac/v1/GoalStatus

  - id: robot
    path: ../../target/release/eyerac-robot-sim
    # A test rig without a gaze cursor: no heartbeat to wait for.
    env: { ARM_HEARTBEAT_TIMEOUT_S: "0" }
    args: --scenario ../../scenarios/hand-over.yml --speed-m-s 1.0 --task-s 0.5
    inputs:
      goal: { source: hand-over/hand-over/goal, queue_policy: backpressure }
      tick: dora/timer/millis/100
    input_types:
      goal: eyerac/v1/TaskGoal
    outputs: [goal_status, arm_state]
    output_types:
      goal_status: eyerac/v1/GoalStatus
      arm_state: eyerac/v1/ArmState
