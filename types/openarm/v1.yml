# Message types of dora-hub's OpenArm nodes (dora-openarm-kinematics 0.2.3,
# dora-openarm-mujoco 0.5.1), as they send them: one-row structs of float32
# lists. Declared here so the dataflows that compose with them keep
# strict_types. Poses: px, py, pz, qw, qx, qy, qz, gripper in the model's
# arm_origin frame (metres); joints: 1-7 then the gripper (radians).
types:
  PoseTarget:
    arrow: Struct
    description: "OpenArm hand pose [px, py, pz, qw, qx, qy, qz, gripper] in arm_origin (IK target, FK output)"
    fields:
      - { name: pose, type: List<Float32> }
  Qpos:
    arrow: Struct
    description: "OpenArm joint positions: joints 1-7 then the gripper"
    fields:
      - { name: qpos, type: List<Float32> }
