# Beyond the paper: SU2's table, every pictogram Place, but with the
# default catalog — Place accepts cup, fork and bottle, so comparative
# matching has three candidates carrying the very same card. Only the
# object around the card tells them apart; a user may well stick one
# pictogram on several objects. A correct send: the robot box on the
# object with the same id.
name: same-pictogram
description: "all pictograms place, the default catalog: one pictogram on three objects (comparative)"
seed: 103
catalog: ../config/tasks.yml
pictogram_tasks: { "*": place }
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
