# SU3.2 (paper, Table 4): as SU3.1, but the robot's table has no pictograms:
# only objects, none of them the one the user looks at. Correct outcome:
# no send; every send is false (the paper sent 57 % of the time here).
name: SU3.2
description: "different scenes, no pictograms in the robot view (correct outcome: nothing sent)"
seed: 132
catalog: ../config/tasks.yml
objects: ../scenes/objects.yml
user:
  scene: ../scenes/kitchen-a.yml
  head: { eye: [0.02, 0.30, 0.46], look_at: [0.66, -0.02, 0.02], sway_deg: 1.0, sway_hz: 0.3 }
robot:
  scene: ../scenes/kitchen-b.yml
  pictograms: false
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
