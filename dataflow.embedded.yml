# EyeRAC embedded default: no hardware. A wire-exact Pupil Capture simulator
# serves Pupil Remote on loopback (port 50120, so a real Capture on 50020 is
# never disturbed) and the real Pupil source node connects to it over ZMQ.
# Components that are not built yet are added as they land; nothing in this
# file is a placeholder.
#   scripts/demo          # sets up, builds and runs this for 20 s
strict_types: true
nodes:
  - id: pupil-capture-sim
    build: cargo build --release --workspace --locked
    path: target/release/eyerac-pupil-capture-sim
    args: --host 127.0.0.1 --port 50120 --gaze scenarios/gaze/centre-and-corners.yml
    env:
      SIM_SEED: "1"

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
    input_types:
      world_image: eyerac/v1/Image
      fixation: eyerac/v1/Fixation
