# EyeRAC embedded default across two machines (dora coordinator + a
# daemon per machine): the same nodes, inputs and settings as
# dataflow.embedded.yml (tests/dataflow.rs checks that nothing but the
# `deploy:` keys and the `../../` of data and library paths differ — change both
# together), placed as on a wheelchair
# with a GPU box beside it:
#   wheelchair  the sources (simulated Pupil Capture + Pupil source, robot
#               camera), the gaze cursor, the user's feedback, the arm, the
#               monitor and live view
#   gpu         the matcher and the localizer (and the YOLO detectors, once
#               trained models exist: with the simulated detectors they are
#               inside the sources)
# Each node runs in its daemon's working folder for the dataflow,
# `_work/<dataflow id>/` under the folder the daemon was started in, so the
# data files nodes open and the operators' libraries are given as `../../…`
# (node executables resolve from this file's folder; start daemons in the
# repository root); the recordings (feedback WAV, live view) land in that
# working folder's out/ unless FEEDBACK_WAV / LIVE_VIEW_SAVE say otherwise.
# Run it (docs/distributed.md; daemons started in the repository root):
#   dora coordinator --interface 0.0.0.0 --port 6013
#   dora daemon --machine-id wheelchair --coordinator-addr COORD_IP --zenoh-peer tcp/COORD_IP:7447
#   dora daemon --machine-id gpu        --coordinator-addr COORD_IP --zenoh-peer tcp/COORD_IP:7447
#   dora build dataflow.distributed.yml && dora start dataflow.distributed.yml --name eyerac --attach
strict_types: true
nodes:
  - id: pupil-capture-sim
    restart_policy: on-failure
    deploy: { machine: wheelchair }
    build: cargo build --release --workspace --locked
    path: target/release/eyerac-pupil-capture-sim
    args: --host 127.0.0.1 --port 50120 --scenario ../../scenarios/su1.yml --fps 10 --render-scale 0.5 --pictogram-detector --publish-gaze
    # dora 1.1 restarts only a node with an open input: a source gets
    # this timer (ignored) so that its restart_policy works.
    inputs:
      keepalive: dora/timer/millis/1000
    outputs: [pictograms]
    output_types:
      pictograms: eyerac/v1/Detections

  - id: robot-camera-sim
    restart_policy: on-failure
    deploy: { machine: wheelchair }
    build: cargo build --release --workspace --locked
    path: target/release/eyerac-robot-camera-sim
    args: --scenario ../../scenarios/su1.yml --fps 10 --object-detector
    shared_memory_pool_size: 32MB
    # dora 1.1 restarts only a node with an open input: a source gets
    # this timer (ignored) so that its restart_policy works.
    inputs:
      keepalive: dora/timer/millis/1000
    outputs: [color, depth, camera_info, detections]
    output_types:
      color: eyerac/v1/Image
      depth: eyerac/v1/DepthImage
      camera_info: eyerac/v1/CameraInfo
      detections: eyerac/v1/Detections

  - id: pupil-source
    deploy: { machine: wheelchair }
    build: cargo build --release --workspace --locked
    path: target/release/eyerac-pupil-source
    shared_memory_pool_size: 64MB
    restart_policy: on-failure
    env:
      PUPIL_HOST: "127.0.0.1"
      PUPIL_PORT: "50120"
      PUPIL_FRAME_FORMAT: bgr
      PUPIL_CAMERA_ID: world
      # Gaze data too: its confidence tells the gaze cursor the eyes are shut.
      PUPIL_GAZE: "1"
    # dora 1.1 restarts only a node with an open input: a source gets
    # this timer (ignored) so that its restart_policy works.
    inputs:
      keepalive: dora/timer/millis/1000
    outputs: [world_image, fixation, gaze]
    output_types:
      world_image: eyerac/v1/Image
      fixation: eyerac/v1/Fixation
      gaze: eyerac/v1/Gaze

  # Dwell on a pictogram → selection (task, cutout of that same frame);
  # the matcher's rejections and the goal status from the localizer (its
  # own refusals and the robot's reports) close each selection.
  - id: gaze-cursor
    # No restart_policy: dora 1.1 refuses it on operator runtime nodes.
    deploy: { machine: wheelchair }
    env:
      EYERAC_CATALOG: ../../config/tasks.yml
    operators:
      - id: gaze-cursor
        build: cargo build --release --workspace --locked
        shared-library: ../../target/release/eyerac_gaze_cursor
        inputs:
          world_image: { source: pupil-source/world_image, queue_size: 4, queue_policy: drop_oldest }
          pictograms: { source: pupil-capture-sim/pictograms, queue_size: 4, queue_policy: drop_oldest }
          fixation: { source: pupil-source/fixation, queue_size: 64, queue_policy: drop_oldest }
          gaze: { source: pupil-source/gaze, queue_size: 32, queue_policy: drop_oldest }
          # Only their arrival counts: a silent one is cued to the user.
          robot_camera: { source: robot-camera-sim/camera_info, queue_size: 1, queue_policy: drop_oldest }
          objects: { source: robot-camera-sim/detections, queue_size: 1, queue_policy: drop_oldest }
          arm_state: { source: arm/arm_state, queue_size: 1, queue_policy: drop_oldest }
          match_result: { source: matcher/matcher/match_result, queue_policy: backpressure }
          goal_status: { source: localizer/goal_status, queue_policy: backpressure }
          tick: dora/timer/millis/100
        input_types:
          world_image: eyerac/v1/Image
          pictograms: eyerac/v1/Detections
          fixation: eyerac/v1/Fixation
          gaze: eyerac/v1/Gaze
          robot_camera: eyerac/v1/CameraInfo
          objects: eyerac/v1/Detections
          arm_state: eyerac/v1/ArmState
          match_result: eyerac/v1/MatchResult
          goal_status: eyerac/v1/GoalStatus
        outputs: [selection, cue, cancel, heartbeat, cutout_ahead]
        output_types:
          selection: eyerac/v1/Selection
          # The cutout a dwell still running will select: the matcher
          # describes it before the selection comes.
          cutout_ahead: eyerac/v1/Image
          cue: eyerac/v1/Cue
          cancel: eyerac/v1/GoalCancel
          # While its goal may run and the stop path is alive: the arm
          # halts without it (the dead-man rule, docs/robot-interface.md).
          heartbeat: eyerac/v1/Heartbeat

  # The user's cutout against the robot's boxes: FLANN-AKAZE, verified.
  - id: matcher
    # No restart_policy: dora 1.1 refuses it on operator runtime nodes.
    deploy: { machine: gpu }
    operators:
      - id: matcher
        build: cargo build --release --workspace --locked
        shared-library: ../../target/release/eyerac_matcher
        inputs:
          selection: { source: gaze-cursor/gaze-cursor/selection, queue_policy: backpressure }
          cutout_ahead: { source: gaze-cursor/gaze-cursor/cutout_ahead, queue_size: 2, queue_policy: drop_oldest }
          color: { source: robot-camera-sim/color, queue_size: 2, queue_policy: drop_oldest }
          detections: { source: robot-camera-sim/detections, queue_size: 2, queue_policy: drop_oldest }
          tick: dora/timer/millis/100
        input_types:
          selection: eyerac/v1/Selection
          cutout_ahead: eyerac/v1/Image
          color: eyerac/v1/Image
          detections: eyerac/v1/Detections
        outputs: [match_result]
        output_types:
          match_result: eyerac/v1/MatchResult

  # Matched box + depth → 3D target in the robot base frame → task goal.
  - id: localizer
    restart_policy: on-failure
    deploy: { machine: gpu }
    build: cargo build --release --workspace --locked
    path: target/release/eyerac-localizer
    env:
      EYERAC_CATALOG: ../../config/tasks.yml
    inputs:
      match_result: { source: matcher/matcher/match_result, queue_policy: backpressure }
      depth: { source: robot-camera-sim/depth, queue_size: 4, queue_policy: drop_oldest }
      camera_info: { source: robot-camera-sim/camera_info, queue_size: 1, queue_policy: drop_oldest }
      goal_status: { source: arm/goal_status, queue_policy: backpressure }
      arm_state: { source: arm/arm_state, queue_size: 4, queue_policy: drop_oldest }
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

  # The arm: dora-hub's OpenArm stack, its MuJoCo model headless as the
  # arm's digital twin (docs/openarm.md), behind EyeRAC's arm contract
  # (docs/robot-interface.md). The arm stands by SU1's table: its origin
  # 0.45 m in front of the base, the right shoulder above the table's
  # middle, 0.30 m up. The robot camera stays where the scenario puts it
  # (it does not follow the simulated arm).
  - id: arm
    restart_policy: on-failure
    deploy: { machine: wheelchair }
    build: cargo build --release --workspace --locked
    path: target/release/eyerac-openarm-adapter
    env:
      OPENARM_BASE_FROM_ARM: "0.45,0.134,0.30,0,0,0"
    inputs:
      goal: { source: localizer/goal, queue_policy: backpressure }
      cancel: { source: gaze-cursor/gaze-cursor/cancel, queue_policy: backpressure }
      heartbeat: { source: gaze-cursor/gaze-cursor/heartbeat, queue_size: 8, queue_policy: backpressure }
      hand_pose: { source: openarm-fk/pose_right, queue_size: 4, queue_policy: drop_oldest }
      # 20 ms: the IK node's 50 Hz; a lost heartbeat halts within 0.35 + 0.02 s.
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

  # dora-hub's OpenArm nodes (pinned: nodes/openarm-adapter/openarm-stack.txt,
  # installed by scripts/setup into .deps/arm).
  - id: openarm-ik
    restart_policy: on-failure
    deploy: { machine: wheelchair }
    path: .deps/arm/bin/dora-openarm-ik
    # Position is what a goal asks; the hand pointing down is a
    # preference: orientation cost 0.5 (default 1.5) lets IK reach the
    # whole table (docs/openarm.md).
    args: --mode right --xml ../../.deps/arm/share/openarm_mujoco/v2/pedestal/pedestal.xml --tick-hz 50 --limit-velocity --ori-cost 0.5
    inputs:
      target_right: { source: arm/target_right, queue_size: 1, queue_policy: drop_oldest }
    input_types:
      target_right: openarm/v1/PoseTarget
    outputs: [position_right, position_left]
    output_types:
      position_right: openarm/v1/Qpos
      position_left: openarm/v1/Qpos

  # The arm's digital twin. A real OpenArm: its driver node in this place,
  # taking `move_position_right` and sending `position_right` (docs/openarm.md).
  - id: openarm-mujoco
    restart_policy: on-failure
    deploy: { machine: wheelchair }
    path: .deps/arm/bin/dora-openarm-mujoco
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
    restart_policy: on-failure
    deploy: { machine: wheelchair }
    path: .deps/arm/bin/dora-openarm-fk
    args: --mode right --xml ../../.deps/arm/share/openarm_mujoco/v2/pedestal/pedestal.xml
    inputs:
      position_right: { source: openarm-mujoco/position_right, queue_size: 1, queue_policy: drop_oldest }
    input_types:
      position_right: openarm/v1/Qpos
    outputs: [pose_right]
    output_types:
      pose_right: openarm/v1/PoseTarget

  # What the user hears: an earcon and a spoken phrase per cue, on the
  # sound card where there is one (FEEDBACK_AUDIO=auto), else recorded to
  # out/feedback.wav with out/feedback.wav.jsonl (docs/feedback.md).
  - id: feedback
    restart_policy: on-failure
    deploy: { machine: wheelchair }
    build: cargo build --release --workspace --locked
    path: target/release/eyerac-feedback
    inputs:
      cue: { source: gaze-cursor/gaze-cursor/cue, queue_policy: backpressure }
    input_types:
      cue: eyerac/v1/Cue

  - id: monitor
    restart_policy: on-failure
    deploy: { machine: wheelchair }
    build: cargo build --release --workspace --locked
    path: target/release/eyerac-monitor
    inputs:
      world_image: { source: pupil-source/world_image, queue_size: 2, queue_policy: drop_oldest }
      fixation: { source: pupil-source/fixation, queue_size: 64, queue_policy: drop_oldest }
      robot_color: { source: robot-camera-sim/color, queue_size: 2, queue_policy: drop_oldest }
      robot_depth: { source: robot-camera-sim/depth, queue_size: 2, queue_policy: drop_oldest }
      robot_camera_info: { source: robot-camera-sim/camera_info, queue_size: 2, queue_policy: drop_oldest }
      pictograms: { source: pupil-capture-sim/pictograms, queue_size: 2, queue_policy: drop_oldest }
      robot_detections: { source: robot-camera-sim/detections, queue_size: 2, queue_policy: drop_oldest }
      selection: { source: gaze-cursor/gaze-cursor/selection, queue_policy: backpressure }
      match_result: { source: matcher/matcher/match_result, queue_policy: backpressure }
      goal: { source: localizer/goal, queue_policy: backpressure }
      goal_status: { source: localizer/goal_status, queue_policy: backpressure }
      # Where the hand ended, per goal done (the looks summary).
      arm_state: { source: arm/arm_state, queue_size: 8, queue_policy: drop_oldest }
    input_types:
      world_image: eyerac/v1/Image
      fixation: eyerac/v1/Fixation
      robot_color: eyerac/v1/Image
      robot_depth: eyerac/v1/DepthImage
      robot_camera_info: eyerac/v1/CameraInfo
      pictograms: eyerac/v1/Detections
      robot_detections: eyerac/v1/Detections
      selection: eyerac/v1/Selection
      match_result: eyerac/v1/MatchResult
      goal: eyerac/v1/TaskGoal
      goal_status: eyerac/v1/GoalStatus
      arm_state: eyerac/v1/ArmState

  # The researcher's live view (rerun): saved to out/live-view.rrd
  # (LIVE_VIEW_SAVE); set LIVE_VIEW_CONNECT to stream to a running viewer
  # as well (docs/live-view.md).
  - id: live-view
    restart_policy: on-failure
    deploy: { machine: wheelchair }
    path: nodes/live-view/live_view.py
    inputs:
      world_image: { source: pupil-source/world_image, queue_size: 2, queue_policy: drop_oldest }
      fixation: { source: pupil-source/fixation, queue_size: 64, queue_policy: drop_oldest }
      robot_color: { source: robot-camera-sim/color, queue_size: 2, queue_policy: drop_oldest }
      robot_depth: { source: robot-camera-sim/depth, queue_size: 2, queue_policy: drop_oldest }
      camera_info: { source: robot-camera-sim/camera_info, queue_size: 2, queue_policy: drop_oldest }
      pictograms: { source: pupil-capture-sim/pictograms, queue_size: 2, queue_policy: drop_oldest }
      detections: { source: robot-camera-sim/detections, queue_size: 2, queue_policy: drop_oldest }
      match_result: { source: matcher/matcher/match_result, queue_policy: backpressure }
      goal: { source: localizer/goal, queue_policy: backpressure }
      goal_status: { source: localizer/goal_status, queue_policy: backpressure }
      cue: { source: gaze-cursor/gaze-cursor/cue, queue_policy: backpressure }
    input_types:
      world_image: eyerac/v1/Image
      fixation: eyerac/v1/Fixation
      robot_color: eyerac/v1/Image
      robot_depth: eyerac/v1/DepthImage
      camera_info: eyerac/v1/CameraInfo
      pictograms: eyerac/v1/Detections
      detections: eyerac/v1/Detections
      match_result: eyerac/v1/MatchResult
      goal: eyerac/v1/TaskGoal
      goal_status: eyerac/v1/GoalStatus
      cue: eyerac/v1/Cue
