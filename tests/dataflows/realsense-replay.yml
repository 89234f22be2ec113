# Test dataflow: the RealSense source replaying a recorded session folder
# (REALSENSE_REPLAY, written by `eyerac-scene render` in the test) into the
# monitor. Run by tests/realsense_source.rs; paths are relative to this folder.
# The test counts every frame the node sent: lossless edges (backpressure),
# or dora's direct zenoh path drops some on a loaded machine.
strict_types: true
nodes:
  - id: realsense
    path: ../../target/release/eyerac-realsense-source
    outputs: [color, depth, camera_info]
    output_types:
      color: eyerac/v1/Image
      depth: eyerac/v1/DepthImage
      camera_info: eyerac/v1/CameraInfo

  - id: monitor
    path: ../../target/release/eyerac-monitor
    inputs:
      robot_color: { source: realsense/color, queue_policy: backpressure }
      robot_depth: { source: realsense/depth, queue_policy: backpressure }
      robot_camera_info: { source: realsense/camera_info, queue_policy: backpressure }
    input_types:
      robot_color: eyerac/v1/Image
      robot_depth: eyerac/v1/DepthImage
      robot_camera_info: eyerac/v1/CameraInfo
