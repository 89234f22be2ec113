# Test dataflow: the RealSense source replaying a recorded session folder
# (REALSENSE_REPLAY, written by `eyerac-scene render` in the test) into the
# monitor. Run by tests/realsense_source.rs; paths are relative to this folder.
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
      robot_color: realsense/color
      robot_depth: realsense/depth
      robot_camera_info: realsense/camera_info
    input_types:
      robot_color: eyerac/v1/Image
      robot_depth: eyerac/v1/DepthImage
      robot_camera_info: eyerac/v1/CameraInfo
