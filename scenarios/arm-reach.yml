# The arm's reach through the whole chain (eyerac-eval arm): SU1's table
# with the bottle toward its far end (scenes/kitchen-a-far-bottle.yml), 0.52 m
# from the OpenArm's shoulder where the embedded default places it. A look
# at its pick card must become a goal the arm refuses as unreachable (and
# the user is told); the cup's drink card, within reach, is reached.
name: arm-reach
description: "drink on the cup (within reach), pick on the bottle at the table's far end (beyond it)"
seed: 108
catalog: ../config/tasks.yml
objects: ../scenes/objects.yml
user:
  scene: ../scenes/kitchen-a-far-bottle.yml
  head: { eye: [0.02, 0.30, 0.46], look_at: [0.70, -0.06, 0.02], sway_deg: 1.0, sway_hz: 0.3 }
robot:
  scene: ../scenes/kitchen-a-far-bottle.yml
  arm: { camera_look_at: { eye: [0.12, -0.10, 0.42], target: [0.72, -0.04, 0.0] } }
  hand_eye: { translation: [0.0, 0.032, 0.058], rpy_deg: [0.0, 0.0, -90.0] }
gaze:
  bias_deg: 0.55
  jitter_deg: 0.1
  looks:
    - { target: "pictogram:cup-1", hold_s: 2.0 }
    - { target: away, hold_s: 0.6 }
    - { target: "pictogram:bottle-1", hold_s: 2.0 }
    - { target: away, hold_s: 0.6 }
selections: 6
