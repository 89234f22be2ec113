# SU1 (paper, Table 4): user and robot see the same table; cup, fork and
# bottle carry Drink, Place and Pick. Every object is detectable and its
# class is allowed by its task: the comparative matcher's home ground.
# A correct send: the robot's box on the object with the same id.
name: SU1
description: "same scene, cup/fork/bottle with drink/place/pick"
seed: 101
catalog: ../config/tasks.yml
objects: ../scenes/objects.yml
user:
  scene: ../scenes/kitchen-a.yml
  head: { eye: [0.02, 0.30, 0.46], look_at: [0.66, -0.02, 0.02], sway_deg: 1.0, sway_hz: 0.3 }
robot:
  scene: ../scenes/kitchen-a.yml
  arm: { camera_look_at: { eye: [0.12, -0.10, 0.42], target: [0.68, 0.0, 0.0] } }
  hand_eye: { translation: [0.0, 0.032, 0.058], rpy_deg: [0.0, 0.0, -90.0] }
gaze:
  bias_deg: 0.55
  jitter_deg: 0.1
  looks:
    - { target: "pictogram:cup-1", hold_s: 2.0 }
    - { target: away, hold_s: 0.6 }
    - { target: "pictogram:fork-1", hold_s: 2.0 }
    - { target: away, hold_s: 0.6 }
    - { target: "pictogram:bottle-1", hold_s: 2.0 }
    - { target: away, hold_s: 0.6 }
    # An off-target glance: on an object, not its pictogram.
    - { target: "object:plate-1", hold_s: 0.5 }
    - { target: away, hold_s: 0.5 }
selections: 100
