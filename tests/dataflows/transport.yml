# Benchmark dataflow: the simulated robot camera (colour 640x480 bgr8 and
# depth, 10 Hz) into the monitor, which reports each stream's age on
# arrival. `eyerac-bench-distributed` runs it on one daemon and across two.
strict_types: true
nodes:
  - id: robot-camera
    path: ../../target/release/eyerac-robot-camera-sim
    args: --scenario ../../scenarios/su1.yml --fps 10
    shared_memory_pool_size: 32MB
    outputs: [color, depth, camera_info]
    output_types:
      color: eyerac/v1/Image
      depth: eyerac/v1/DepthImage
      camera_info: eyerac/v1/CameraInfo

  - id: monitor
    path: ../../target/release/eyerac-monitor
    inputs:
      robot_color: { source: robot-camera/color, queue_size: 2, queue_policy: drop_oldest }
      robot_depth: { source: robot-camera/depth, queue_size: 2, queue_policy: drop_oldest }
    input_types:
      robot_color: eyerac/v1/Image
      robot_depth: eyerac/v1/DepthImage
