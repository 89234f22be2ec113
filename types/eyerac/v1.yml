# EyeRAC message types (URNs eyerac/v1/<Name>). The Rust side is
# crates/eyerac-schema; tests/schema_contract.rs checks the two agree.
# Every message is one row of an Arrow Struct; boxes are in pixels of the
# frame the message names (origin top-left); `timestamp` is the source
# device's clock in seconds, `host_timestamp` the host's Unix clock.
types:
  FrameRef:
    arrow: Struct
    description: "Which frame of which camera: camera id, frame index, device and host timestamps (s)"
    fields:
      - { name: camera_id, type: Utf8 }
      - { name: frame_index, type: UInt64 }
      - { name: timestamp, type: Float64 }
      - { name: host_timestamp, type: Float64 }
  Image:
    arrow: Struct
    description: "Superset of std/media/v1/Image (bgr8, rgb8, mono8) with the frame it is"
    fields:
      - { name: width, type: UInt32 }
      - { name: height, type: UInt32 }
      - { name: encoding, type: Utf8 }
      - { name: data, type: LargeBinary }
      - { name: frame, type: eyerac/v1/FrameRef }
  DepthImage:
    arrow: Struct
    description: "mono16 little-endian depth in units of depth_scale metres; 0 = no depth"
    fields:
      - { name: width, type: UInt32 }
      - { name: height, type: UInt32 }
      - { name: encoding, type: Utf8 }
      - { name: data, type: LargeBinary }
      - { name: depth_scale, type: Float32 }
      - { name: frame, type: eyerac/v1/FrameRef }
  Intrinsics:
    arrow: Struct
    description: "Pinhole intrinsics with distortion (librealsense model names, coeffs k1 k2 p1 p2 k3)"
    fields:
      - { name: width, type: UInt32 }
      - { name: height, type: UInt32 }
      - { name: fx, type: Float64 }
      - { name: fy, type: Float64 }
      - { name: ppx, type: Float64 }
      - { name: ppy, type: Float64 }
      - { name: model, type: Utf8 }
      - { name: coeffs, type: List<Float64> }
  CameraInfo:
    arrow: Struct
    description: "RGB-D camera model: colour and depth intrinsics, depth->colour extrinsics, pose in the robot base frame (null when unknown)"
    fields:
      - { name: camera_id, type: Utf8 }
      - { name: color, type: eyerac/v1/Intrinsics }
      - { name: depth, type: eyerac/v1/Intrinsics }
      - { name: color_from_depth, type: std/math/v1/Transform }
      - { name: depth_scale, type: Float32 }
      - { name: base_from_camera, type: std/math/v1/Pose }
      - { name: timestamp, type: Float64 }
  Detections:
    arrow: Struct
    description: "Superset of std/vision/v1/Detection: boxes, their class ids, and the frame they were computed on"
    fields:
      - { name: boxes, type: List<std/vision/v1/BoundingBox> }
      - { name: class_ids, type: List<UInt32> }
      - { name: frame, type: eyerac/v1/FrameRef }
      - { name: image_width, type: UInt32 }
      - { name: image_height, type: UInt32 }
      - { name: model, type: Utf8 }
  Fixation:
    arrow: Struct
    description: "One datum of Pupil's online fixation detector (id repeats while dwelling; timestamp = window start, Pupil clock)"
    fields:
      - { name: id, type: UInt64 }
      - { name: timestamp, type: Float64 }
      - { name: host_timestamp, type: Float64 }
      - { name: norm_x, type: Float64 }
      - { name: norm_y, type: Float64 }
      - { name: duration_ms, type: Float64 }
      - { name: dispersion_deg, type: Float64 }
      - { name: confidence, type: Float64 }
      - { name: method, type: Utf8 }
  Gaze:
    arrow: Struct
    description: "One Pupil gaze datum (topic, Pupil and host timestamps, normalized position, confidence)"
    fields:
      - { name: topic, type: Utf8 }
      - { name: timestamp, type: Float64 }
      - { name: host_timestamp, type: Float64 }
      - { name: norm_x, type: Float64 }
      - { name: norm_y, type: Float64 }
      - { name: confidence, type: Float64 }
  Selection:
    arrow: Struct
    description: "A task selected by gaze: task, allowed object classes, pictogram box, cutout of the source frame, optional secondary cutout"
    fields:
      - { name: selection_id, type: UInt64 }
      - { name: task, type: Utf8 }
      - { name: allowed_classes, type: List<Utf8> }
      - { name: pictogram, type: std/vision/v1/BoundingBox }
      - { name: cutout, type: eyerac/v1/Image }
      - { name: cutout_x, type: UInt32 }
      - { name: cutout_y, type: UInt32 }
      - { name: fixation_id, type: UInt64 }
      - { name: dwell_ms, type: Float64 }
      # when the dwell was complete, host clock (Unix s): latency starts here
      - { name: dwell_end_host, type: Float64 }
      # host clock (Unix s) after which no goal of this selection may start
      - { name: deadline_host, type: Float64 }
      - { name: secondary_classes, type: List<Utf8> }
      - { name: secondary_cutout, type: eyerac/v1/Image }
      # the build and load instant of the operator that made it (hot swaps show in the data)
      - { name: producer, type: Utf8 }
  MatchResult:
    arrow: Struct
    description: "Matcher decision for one object of a selection: robot box and class, or rejected with a reason"
    fields:
      - { name: selection_id, type: UInt64 }
      - { name: task, type: Utf8 }
      - { name: role, type: Utf8 }
      - { name: method, type: Utf8 }
      - { name: accepted, type: Boolean }
      - { name: object, type: std/vision/v1/BoundingBox }
      - { name: class_id, type: UInt32 }
      - { name: rejection, type: Utf8 }
      - { name: good_matches, type: UInt32 }
      - { name: inliers, type: UInt32 }
      - { name: score, type: Float64 }
      - { name: robot_frame, type: eyerac/v1/FrameRef }
      - { name: deadline_host, type: Float64 }
      # the object's pictogram card in the robot image: TL, TR, BR, BL as x, y pixels, or empty
      - { name: card, type: List<Float64> }
      - { name: producer, type: Utf8 }
  TaskGoal:
    arrow: Struct
    description: "Task for the robot: target pose and object point cloud in the robot base frame"
    fields:
      - { name: goal_id, type: Utf8 }
      - { name: selection_id, type: UInt64 }
      - { name: task, type: Utf8 }
      - { name: frame_id, type: Utf8 }
      - { name: target, type: std/math/v1/Pose }
      - { name: extent, type: std/math/v1/Vector3 }
      - { name: points, type: std/media/v1/PointCloud }
      - { name: secondary_target, type: std/math/v1/Pose }
      - { name: timestamp, type: Float64 }
      # host clock (Unix s) after which the arm refuses to start the goal
      - { name: deadline_host, type: Float64 }
  ArmState:
    arrow: Struct
    description: "Robot arm state: end-effector pose in the base frame, whether a goal is moving it, which goal it executes (empty: none)"
    fields:
      - { name: frame_id, type: Utf8 }
      - { name: ee_pose, type: std/math/v1/Pose }
      - { name: moving, type: Boolean }
      - { name: goal_id, type: Utf8 }
      - { name: timestamp, type: Float64 }
  GoalStatus:
    arrow: Struct
    description: "Robot's report on a goal: accepted, executing, succeeded, aborted, canceled"
    fields:
      - { name: goal_id, type: Utf8 }
      - { name: status, type: Utf8 }
      - { name: message, type: Utf8 }
      - { name: timestamp, type: Float64 }
  Cue:
    arrow: Struct
    description: "Gaze cursor feedback for the user: selected, secondary-selected, sent, rejected, cancelled, robot-done, timeout, fault, recovered"
    fields:
      - { name: kind, type: Utf8 }
      - { name: task, type: Utf8 }
      - { name: text, type: Utf8 }
      - { name: selection_id, type: UInt64 }
      - { name: timestamp, type: Float64 }
  GoalCancel:
    arrow: Struct
    description: "Request to cancel a running task goal (the stop pictogram)"
    fields:
      - { name: goal_id, type: Utf8 }
      - { name: reason, type: Utf8 }
      - { name: timestamp, type: Float64 }
  Heartbeat:
    arrow: Struct
    description: "The gaze cursor's dead-man signal while its goal may run: the user's stop path (eye tracker, pictogram detector, gaze cursor) is alive"
    fields:
      - { name: goal_id, type: Utf8 }
      - { name: timestamp, type: Float64 }
