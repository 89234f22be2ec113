# Test dataflow: the OpenArm arm adapter driving dora-hub's OpenArm stack
# (dora-openarm-ik → dora-openarm-mujoco, headless → dora-openarm-fk) with
# goals for SU1's objects from a scripted localizer + gaze cursor
# (tests/src/bin/arm_driver.rs). Run by tests/openarm.rs.
strict_types: true
nodes:
  - id: driver
    path: ../../target/release/eyerac-test-arm-driver
    env:
      DRIVER_SCENARIO: ../../scenarios/su1.yml
    inputs:
      tick: dora/timer/millis/100
      goal_status: { source: arm/goal_status, queue_policy: backpressure }
      arm_state: { source: arm/arm_state, queue_size: 4, queue_policy: drop_oldest }
    input_types:
      goal_status: eyerac/v1/GoalStatus
      arm_state: eyerac/v1/ArmState
    outputs: [goal, cancel, heartbeat]
    output_types:
      goal: eyerac/v1/TaskGoal
      cancel: eyerac/v1/GoalCancel
      heartbeat: eyerac/v1/Heartbeat

  - id: arm
    path: ../../target/release/eyerac-openarm-adapter
    env:
      # As dataflow.embedded.yml places the arm by SU1's table.
      OPENARM_BASE_FROM_ARM: "0.45,0.134,0.30,0,0,0"
      OPENARM_TASK_S: "0.5"
    inputs:
      goal: { source: driver/goal, queue_policy: backpressure }
      cancel: { source: driver/cancel, queue_policy: backpressure }
      heartbeat: { source: driver/heartbeat, queue_size: 8, queue_policy: backpressure }
      hand_pose: { source: openarm-fk/pose_right, queue_size: 4, queue_policy: drop_oldest }
      tick: dora/timer/millis/20
    input_types:
      goal: eyerac/v1/TaskGoal
      cancel: eyerac/v1/GoalCancel
      heartbeat: eyerac/v1/Heartbeat
      hand_pose: openarm/v1/PoseTarget
    outputs: [goal_status, arm_state, target_right]
    output_types:
      goal_status: eyerac/v1/GoalStatus
      arm_state: eyerac/v1/ArmState
      target_right: openarm/v1/PoseTarget

  - id: openarm-ik
    path: ../../.deps/arm/bin/dora-openarm-ik
    # Position is what a goal asks; the hand's orientation (pointing
    # down) is a preference: a lower orientation cost than the default
    # 1.5 lets IK reach the whole table (docs/openarm.md).
    args: --mode right --xml ../../.deps/arm/share/openarm_mujoco/v2/pedestal/pedestal.xml --tick-hz 50 --limit-velocity --ori-cost 0.5
    inputs:
      target_right: { source: arm/target_right, queue_size: 1, queue_policy: drop_oldest }
    input_types:
      target_right: openarm/v1/PoseTarget
    outputs: [position_right, position_left]
    output_types:
      position_right: openarm/v1/Qpos
      position_left: openarm/v1/Qpos

  - id: openarm-mujoco
    path: ../../.deps/arm/bin/dora-openarm-mujoco
    args: --xml ../../.deps/arm/share/openarm_mujoco/v2/pedestal/pedestal.xml
    inputs:
      move_position_right: { source: openarm-ik/position_right, queue_size: 1, queue_policy: drop_oldest }
      request_position: dora/timer/millis/20
    input_types:
      move_position_right: openarm/v1/Qpos
    outputs: [position_right]
    output_types:
      position_right: openarm/v1/Qpos

  - id: openarm-fk
    path: ../../.deps/arm/bin/dora-openarm-fk
    args: --mode right --xml ../../.deps/arm/share/openarm_mujoco/v2/pedestal/pedestal.xml
    inputs:
      position_right: { source: openarm-mujoco/position_right, queue_size: 1, queue_policy: drop_oldest }
    input_types:
      position_right: openarm/v1/Qpos
    outputs: [pose_right]
    output_types:
      pose_right: openarm/v1/PoseTarget
