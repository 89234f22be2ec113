# Benchmark dataflow for scripts/bench-pupil: the Pupil transport alone.
# The Capture simulator publishes its 1280x720 test pattern at 30 fps (no
# scene rendering), the Pupil source decodes it and the monitor measures
# age on arrival.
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
