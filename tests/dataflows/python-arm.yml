# Test dataflow: the example arm node in Python (examples/python-arm), the
# contract an integrator's arm keeps, against the same scripted localizer +
# gaze cursor as the OpenArm stack (tests/src/bin/arm_driver.rs). Run by
# tests/openarm.rs.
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
    path: ../../examples/python-arm/example_arm.py
    env:
      # The OpenArm's right shoulder where the embedded default places it.
      ARM_SHOULDER_M: "0.45,-0.02,0.30"
    inputs:
      goal: { source: driver/goal, queue_policy: backpressure }
      cancel: { source: driver/cancel, queue_policy: backpressure }
      heartbeat: { source: driver/heartbeat, queue_size: 8, queue_policy: backpressure }
      tick: dora/timer/millis/20
    input_types:
      goal: eyerac/v1/TaskGoal
      cancel: eyerac/v1/GoalCancel
      heartbeat: eyerac/v1/Heartbeat
    outputs: [goal_status, arm_state]
    output_types:
      goal_status: eyerac/v1/GoalStatus
      arm_state: eyerac/v1/ArmState
