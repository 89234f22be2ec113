# EyeRAC on real hardware: Pupil Capture running on this machine (Pupil
# Remote on 127.0.0.1:50020). Components that are not built yet (RealSense
# source, YOLO operators, gaze cursor, matcher, localizer) are added here as
# they land; nothing in this file is a placeholder.
#   dora run dataflow.yml            # or: dora up && dora start dataflow.yml
strict_types: true
nodes:
  - id: pupil-source
    build: cargo build --release --workspace --locked
    path: target/release/eyerac-pupil-source
    # A 1280x720 bgr frame is 2.7 MB: the 8 MB default pool would silently copy.
    shared_memory_pool_size: 64MB
    restart_policy: on-failure
    env:
      PUPIL_HOST: "127.0.0.1"
      PUPIL_PORT: "50020"
      PUPIL_FRAME_FORMAT: bgr
      PUPIL_CAMERA_ID: world
    # dora 1.1 restarts only a node with an open input: a source gets
    # this timer (ignored) so that its restart_policy works.
    inputs:
      keepalive: dora/timer/millis/1000
    outputs: [world_image, fixation]
    output_types:
      world_image: eyerac/v1/Image
      fixation: eyerac/v1/Fixation

  - id: monitor
    restart_policy: on-failure
    build: cargo build --release --workspace --locked
    path: target/release/eyerac-monitor
    inputs:
      # Frames: keep only the newest two, so a slow consumer never backs up 30 fps.
      world_image: { source: pupil-source/world_image, queue_size: 2, queue_policy: drop_oldest }
      fixation: { source: pupil-source/fixation, queue_size: 64, queue_policy: drop_oldest }
    input_types:
      world_image: eyerac/v1/Image
      fixation: eyerac/v1/Fixation

  # The researcher's live view (rerun; optional: remove this node to run
  # without it). Saved to out/live-view.rrd (LIVE_VIEW_SAVE); stream to a
  # running viewer with LIVE_VIEW_CONNECT=rerun+http://HOST:9876/proxy, or
  # LIVE_VIEW_SPAWN=1 to start one here (docs/live-view.md).
  - id: live-view
    restart_policy: on-failure
    path: nodes/live-view/live_view.py
    inputs:
      world_image: { source: pupil-source/world_image, queue_size: 2, queue_policy: drop_oldest }
      fixation: { source: pupil-source/fixation, queue_size: 64, queue_policy: drop_oldest }
    input_types:
      world_image: eyerac/v1/Image
      fixation: eyerac/v1/Fixation
