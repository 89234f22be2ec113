# Test dataflow: the real gaze-cursor operator, loaded by dora's runtime,
# against a scripted peer (tests/src/bin/cursor_driver.rs). Run by
# tests/operators.rs; paths are relative to this folder.
strict_types: true
nodes:
  - id: driver
    path: ../../target/release/eyerac-test-cursor-driver
    inputs:
      tick: dora/timer/millis/33
      selection: { source: gaze-cursor/gaze-cursor/selection, queue_policy: backpressure }
      cue: { source: gaze-cursor/gaze-cursor/cue, queue_policy: backpressure }
      cutout_ahead: { source: gaze-cursor/gaze-cursor/cutout_ahead, queue_policy: backpressure }
      cancel: { source: gaze-cursor/gaze-cursor/cancel, queue_policy: backpressure }
      heartbeat: { source: gaze-cursor/gaze-cursor/heartbeat, queue_policy: backpressure }
    input_types:
      selection: eyerac/v1/Selection
      cutout_ahead: eyerac/v1/Image
      cue: eyerac/v1/Cue
      cancel: eyerac/v1/GoalCancel
      heartbeat: eyerac/v1/Heartbeat
    outputs: [world_image, pictograms, fixation, goal_status]
    output_types:
      world_image: eyerac/v1/Image
      pictograms: eyerac/v1/Detections
      fixation: eyerac/v1/Fixation
      goal_status: eyerac/v1/GoalStatus

  - id: gaze-cursor
    env:
      EYERAC_CATALOG: ../../config/tasks.yml
    operators:
      - id: gaze-cursor
        shared-library: ../../target/release/eyerac_gaze_cursor
        inputs:
          world_image: { source: driver/world_image, queue_size: 4, queue_policy: drop_oldest }
          pictograms: driver/pictograms
          fixation: driver/fixation
          goal_status: { source: driver/goal_status, queue_policy: backpressure }
          tick: dora/timer/millis/100
        input_types:
          world_image: eyerac/v1/Image
          pictograms: eyerac/v1/Detections
          fixation: eyerac/v1/Fixation
          goal_status: eyerac/v1/GoalStatus
        outputs: [selection, cue, cancel, heartbeat, cutout_ahead]
        output_types:
          selection: eyerac/v1/Selection
          heartbeat: eyerac/v1/Heartbeat
          # The cutout a dwell still running will select: the matcher
          # describes it before the selection comes.
          cutout_ahead: eyerac/v1/Image
          cue: eyerac/v1/Cue
          cancel: eyerac/v1/GoalCancel

  # What the user hears, recorded (no audio device in CI).
  - id: feedback
    path: ../../target/release/eyerac-feedback
    env:
      FEEDBACK_AUDIO: wav
    inputs:
      cue: { source: gaze-cursor/gaze-cursor/cue, queue_policy: backpressure }
    input_types:
      cue: eyerac/v1/Cue
