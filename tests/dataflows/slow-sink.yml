# Test dataflow: the RealSense source replays a recorded session folder
# (REALSENSE_REPLAY) fast and ends, while a slow consumer is still working
# through its queued inputs. Run by tests/realsense_source.rs; paths are
# relative to this folder. Lossless edges (backpressure): what is tested is
# the node loop, not dora's lossy direct path.
strict_types: true
nodes:
  - id: realsense
    path: ../../target/release/eyerac-realsense-source
    args: --speed 10
    outputs: [color, depth, camera_info]
    output_types:
      color: eyerac/v1/Image
      depth: eyerac/v1/DepthImage
      camera_info: eyerac/v1/CameraInfo

  - id: sink
    path: ../../target/release/eyerac-test-slow-sink
    env:
      SINK_DELAY_MS: "100"
    inputs:
      color: { source: realsense/color, queue_size: 64, queue_policy: backpressure }
      depth: { source: realsense/depth, queue_size: 64, queue_policy: backpressure }
      camera_info: { source: realsense/camera_info, queue_size: 64, queue_policy: backpressure }
