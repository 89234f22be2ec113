# EyeRAC embedded default: no hardware. The scene simulator renders set-up
# case SU1 (scenarios/su1.yml) for both cameras: a wire-exact Pupil Capture
# simulator serves the user's head-camera view and gaze on loopback (port
# 50120, so a real Capture on 50020 is never disturbed) and the real Pupil
# source node connects to it over ZMQ; the robot's RGB-D camera is simulated
# from the same 3D scene. World frames run at 10 Hz here: two cores also
# ray-cast both views (see docs/scene-simulator.md).
# Components that are not built yet are added as they land; nothing in this
# file is a placeholder.
#   scripts/demo          # sets up, builds and runs this for 20 s
strict_types: true
nodes:
  - id: pupil-capture-sim
    build: cargo build --release --workspace --locked
    path: target/release/eyerac-pupil-capture-sim
    args: --host 127.0.0.1 --port 50120 --scenario scenarios/su1.yml --fps 10 --render-scale 0.5

  - id: robot-camera-sim
    build: cargo build --release --workspace --locked
    path: target/release/eyerac-robot-camera-sim
    args: --scenario scenarios/su1.yml --fps 10
    shared_memory_pool_size: 32MB
    outputs: [color, depth, camera_info]
    output_types:
      color: eyerac/v1/Image
      depth: eyerac/v1/DepthImage
      camera_info: eyerac/v1/CameraInfo

  - id: pupil-source
    build: cargo build --release --workspace --locked
    path: target/release/eyerac-pupil-source
    shared_memory_pool_size: 64MB
    restart_policy: on-failure
    env:
      PUPIL_HOST: "127.0.0.1"
      PUPIL_PORT: "50120"
      PUPIL_FRAME_FORMAT: bgr
      PUPIL_CAMERA_ID: world
    outputs: [world_image, fixation]
    output_types:
      world_image: eyerac/v1/Image
      fixation: eyerac/v1/Fixation

  - id: monitor
    build: cargo build --release --workspace --locked
    path: target/release/eyerac-monitor
    inputs:
      world_image: { source: pupil-source/world_image, queue_size: 2, queue_policy: drop_oldest }
      fixation: { source: pupil-source/fixation, queue_size: 64, queue_policy: drop_oldest }
      robot_color: { source: robot-camera-sim/color, queue_size: 2, queue_policy: drop_oldest }
      robot_depth: { source: robot-camera-sim/depth, queue_size: 2, queue_policy: drop_oldest }
      robot_camera_info: { source: robot-camera-sim/camera_info, queue_size: 2, queue_policy: drop_oldest }
    input_types:
      world_image: eyerac/v1/Image
      fixation: eyerac/v1/Fixation
      robot_color: eyerac/v1/Image
      robot_depth: eyerac/v1/DepthImage
      robot_camera_info: eyerac/v1/CameraInfo

  # The researcher's live view (rerun): saved to out/live-view.rrd
  # (LIVE_VIEW_SAVE); set LIVE_VIEW_CONNECT to stream to a running viewer
  # as well (docs/live-view.md).
  - id: live-view
    path: nodes/live-view/live_view.py
    inputs:
      world_image: { source: pupil-source/world_image, queue_size: 2, queue_policy: drop_oldest }
      fixation: { source: pupil-source/fixation, queue_size: 64, queue_policy: drop_oldest }
      robot_color: { source: robot-camera-sim/color, queue_size: 2, queue_policy: drop_oldest }
      robot_depth: { source: robot-camera-sim/depth, queue_size: 2, queue_policy: drop_oldest }
      camera_info: { source: robot-camera-sim/camera_info, queue_size: 2, queue_policy: drop_oldest }
    input_types:
      world_image: eyerac/v1/Image
      fixation: eyerac/v1/Fixation
      robot_color: eyerac/v1/Image
      robot_depth: eyerac/v1/DepthImage
      camera_info: eyerac/v1/CameraInfo
