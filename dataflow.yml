# EyeRAC on real hardware: the whole system. Start it with
#   dora run dataflow.yml            # or: dora up && dora start dataflow.yml
# Hardware endpoints, each in one place below:
#   Pupil Capture  pupil-source's PUPIL_HOST / PUPIL_PORT (Pupil Remote, 50020);
#                  Capture needs Pupil Remote and the online Fixation Detector
#                  on, and the glasses calibrated (docs/pupil-core.md)
#   RealSense      realsense's REALSENSE_SERIAL (empty: the first camera found);
#                  the node is built with librealsense (--features live)
#   the arm        the four arm nodes at the end: dora-hub's OpenArm IK and FK
#                  around openarm-mujoco, the arm's digital twin where no
#                  registry package drives a real arm; a real OpenArm's driver
#                  replaces that one node (docs/openarm.md)
# Before a first run: set the localizer's LOCALIZER_HAND_EYE (camera → hand)
# with the hand-eye calibration (`eyerac-localize hand-eye <views> --write
# dataflow.yml`, docs/localizer.md); without it the live camera sends no
# pose and the localizer refuses every match (the user hears why).
# The detectors are the shipped YOLOv12n models (models/README.md), both
# below their bars: the object model finds a third of the forks and spoons,
# each at the operating threshold its card chose on validation views.
# dataflow.embedded.yml is this file with the two cameras simulated and the
# detectors replaced by the scene's truth; tests/dataflow.rs checks that
# nothing else differs, node by node.
strict_types: true
nodes:
  - id: pupil-source
    build: cargo build --release --workspace --locked
    path: target/release/eyerac-pupil-source
    shared_memory_pool_size: 64MB
    restart_policy: on-failure
    env:
      PUPIL_HOST: "127.0.0.1"
      PUPIL_PORT: "50020"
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

  # The robot's RGB-D camera (Intel RealSense D4xx), live.
  - id: realsense
    restart_policy: on-failure
    build: cargo build --release --locked -p eyerac-realsense-source --features live
    path: target/release/eyerac-realsense-source
    args: --live
    env:
      REALSENSE_SERIAL: ""
    shared_memory_pool_size: 32MB
    # dora 1.1 restarts only a node with an open input: a source gets
    # this timer (ignored) so that its restart_policy works.
    inputs:
      keepalive: dora/timer/millis/1000
    outputs: [color, depth, camera_info]
    output_types:
      color: eyerac/v1/Image
      depth: eyerac/v1/DepthImage
      camera_info: eyerac/v1/CameraInfo

  # The pictogram detector: YOLOv12n on the 192 px square of the head
  # camera's frame around the latest fixation (models/pictograms.json: the
  # thresholds chosen on detector-val, stop's its own).
  - id: yolo-pictograms
    # No restart_policy: dora 1.1 refuses it on operator runtime nodes.
    env:
      YOLO_MODEL: models/pictograms.onnx
      YOLO_CATALOG: config/tasks.yml
      YOLO_ROI_PX: "192"
      YOLO_CONFIDENCE: "0.70"
      YOLO_CLASS_CONFIDENCE: "stop=0.05"
      # One thread: two detectors and the chain share two cores. Not niced:
      # it carries the stop pictogram.
      YOLO_THREADS: "1"
    operators:
      - id: yolo
        build: cargo build --release --workspace --locked
        shared-library: target/release/eyerac_yolo
        inputs:
          image: { source: pupil-source/world_image, queue_size: 2, queue_policy: drop_oldest }
          fixation: { source: pupil-source/fixation, queue_size: 64, queue_policy: drop_oldest }
        input_types:
          image: eyerac/v1/Image
          fixation: eyerac/v1/Fixation
        outputs: [detections]
        output_types:
          detections: eyerac/v1/Detections

  # The object detector on the robot camera's colour frames.
  - id: yolo-objects
    # No restart_policy: dora 1.1 refuses it on operator runtime nodes.
    env:
      YOLO_MODEL: models/objects.onnx
      # models/objects.json: threshold.confidence
      YOLO_CONFIDENCE: "0.20"
      # Two detectors and the chain share two cores: one thread each, and
      # this one yields to the decision's nodes (the matcher waits on none
      # of its backlog, only on its newest frame).
      YOLO_THREADS: "1"
      YOLO_NICE: "10"
      # Every frame for 1.5 s after the gaze cursor's cutout_ahead (half
      # way through a dwell: the selection and its match fall inside), four
      # a second otherwise (the gaze cursor's fault watch hears it).
      YOLO_TRIGGER_HOLD_S: "1.5"
      YOLO_IDLE_PERIOD_S: "0.25"
      # A frame that waited behind the last run (0.1 s longer on its way
      # than the quickest of late) is passed over: the newest one is behind
      # it (a slow machine otherwise gave the matcher boxes 1.2 s old; the
      # matcher wants them under 1 s). Not on the pictogram detector: it
      # carries the stop and keeps every frame.
      YOLO_MAX_FRAME_WAIT_S: "0.1"
    operators:
      - id: yolo
        build: cargo build --release --workspace --locked
        shared-library: target/release/eyerac_yolo
        inputs:
          # The newest frame only: a decision wants the freshest boxes, not a backlog.
          image: { source: realsense/color, queue_size: 1, queue_policy: drop_oldest }
          # A dwell under way: its decision will want the newest boxes.
          trigger: { source: gaze-cursor/gaze-cursor/cutout_ahead, queue_size: 1, queue_policy: drop_oldest }
        input_types:
          image: eyerac/v1/Image
          trigger: eyerac/v1/Image
        outputs: [detections]
        output_types:
          detections: eyerac/v1/Detections

  # Dwell on a pictogram → selection (task, cutout of that same frame);
  # the matcher's rejections and the goal status from the localizer (its
  # own refusals and the robot's reports) close each selection.
  - id: gaze-cursor
    # No restart_policy: dora 1.1 refuses it on operator runtime nodes.
    env:
      EYERAC_CATALOG: config/tasks.yml
    operators:
      - id: gaze-cursor
        build: cargo build --release --workspace --locked
        shared-library: target/release/eyerac_gaze_cursor
        inputs:
          world_image: { source: pupil-source/world_image, queue_size: 4, queue_policy: drop_oldest }
          pictograms: { source: yolo-pictograms/yolo/detections, queue_size: 4, queue_policy: drop_oldest }
          fixation: { source: pupil-source/fixation, queue_size: 64, queue_policy: drop_oldest }
          gaze: { source: pupil-source/gaze, queue_size: 32, queue_policy: drop_oldest }
          # Only their arrival counts: a silent one is cued to the user.
          robot_camera: { source: realsense/camera_info, queue_size: 1, queue_policy: drop_oldest }
          objects: { source: yolo-objects/yolo/detections, queue_size: 1, queue_policy: drop_oldest }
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
    operators:
      - id: matcher
        build: cargo build --release --workspace --locked
        shared-library: target/release/eyerac_matcher
        inputs:
          selection: { source: gaze-cursor/gaze-cursor/selection, queue_policy: backpressure }
          cutout_ahead: { source: gaze-cursor/gaze-cursor/cutout_ahead, queue_size: 2, queue_policy: drop_oldest }
          color: { source: realsense/color, queue_size: 2, queue_policy: drop_oldest }
          detections: { source: yolo-objects/yolo/detections, queue_size: 2, queue_policy: drop_oldest }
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
    build: cargo build --release --workspace --locked
    path: target/release/eyerac-localizer
    env:
      EYERAC_CATALOG: config/tasks.yml
    inputs:
      match_result: { source: matcher/matcher/match_result, queue_policy: backpressure }
      depth: { source: realsense/depth, queue_size: 4, queue_policy: drop_oldest }
      camera_info: { source: realsense/camera_info, queue_size: 1, queue_policy: drop_oldest }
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
  # (docs/robot-interface.md). OPENARM_BASE_FROM_ARM places the arm in the
  # robot base frame: measure it on the rig (this value is the embedded
  # default's, by its simulated table).
  - id: arm
    restart_policy: on-failure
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
    path: .deps/arm/bin/dora-openarm-ik
    # Position is what a goal asks; the hand pointing down is a
    # preference: orientation cost 0.5 (default 1.5) lets IK reach the
    # whole table (docs/openarm.md).
    args: --mode right --xml .deps/arm/share/openarm_mujoco/v2/pedestal/pedestal.xml --tick-hz 50 --limit-velocity --ori-cost 0.5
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
    path: .deps/arm/bin/dora-openarm-mujoco
    args: --xml .deps/arm/share/openarm_mujoco/v2/pedestal/pedestal.xml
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
    path: .deps/arm/bin/dora-openarm-fk
    args: --mode right --xml .deps/arm/share/openarm_mujoco/v2/pedestal/pedestal.xml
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
    build: cargo build --release --workspace --locked
    path: target/release/eyerac-feedback
    inputs:
      cue: { source: gaze-cursor/gaze-cursor/cue, queue_policy: backpressure }
    input_types:
      cue: eyerac/v1/Cue

  - id: monitor
    restart_policy: on-failure
    build: cargo build --release --workspace --locked
    path: target/release/eyerac-monitor
    inputs:
      world_image: { source: pupil-source/world_image, queue_size: 2, queue_policy: drop_oldest }
      fixation: { source: pupil-source/fixation, queue_size: 64, queue_policy: drop_oldest }
      robot_color: { source: realsense/color, queue_size: 2, queue_policy: drop_oldest }
      robot_depth: { source: realsense/depth, queue_size: 2, queue_policy: drop_oldest }
      robot_camera_info: { source: realsense/camera_info, queue_size: 2, queue_policy: drop_oldest }
      pictograms: { source: yolo-pictograms/yolo/detections, queue_size: 2, queue_policy: drop_oldest }
      robot_detections: { source: yolo-objects/yolo/detections, queue_size: 2, queue_policy: drop_oldest }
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
    path: nodes/live-view/live_view.py
    inputs:
      world_image: { source: pupil-source/world_image, queue_size: 2, queue_policy: drop_oldest }
      fixation: { source: pupil-source/fixation, queue_size: 64, queue_policy: drop_oldest }
      robot_color: { source: realsense/color, queue_size: 2, queue_policy: drop_oldest }
      robot_depth: { source: realsense/depth, queue_size: 2, queue_policy: drop_oldest }
      camera_info: { source: realsense/camera_info, queue_size: 2, queue_policy: drop_oldest }
      pictograms: { source: yolo-pictograms/yolo/detections, queue_size: 2, queue_policy: drop_oldest }
      detections: { source: yolo-objects/yolo/detections, queue_size: 2, queue_policy: drop_oldest }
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
