# The task added after the paper's set (docs/adding-a-task.md): the user
# looks at the hand-over card on the book, then the drink and pick cards.
# A correct send: the robot's box on book-1 for hand-over.
name: hand-over
description: "the added hand-over task: its card on a book, beside drink and pick"
seed: 101
catalog: ../config/tasks.yml
objects: ../scenes/objects.yml
user:
  scene: ../scenes/kitchen-hand-over.yml
  head: { eye: [0.02, 0.30, 0.46], look_at: [0.66, -0.02, 0.02], sway_deg: 1.0, sway_hz: 0.3 }
robot:
  scene: ../scenes/kitchen-hand-over.yml
  arm: { camera_look_at: { eye: [0.12, -0.10, 0.42], target: [0.68, 0.0, 0.0] } }
  hand_eye: { translation: [0.0, 0.032, 0.058], rpy_deg: [0.0, 0.0, -90.0] }
gaze:
  bias_deg: 0.55
  jitter_deg: 0.1
  looks:
    - { target: "pictogram:book-1", hold_s: 2.0 }
    - { target: away, hold_s: 0.6 }
    - { target: "pictogram:cup-1", hold_s: 2.0 }
    - { target: away, hold_s: 0.6 }
    - { target: "pictogram:bottle-1", hold_s: 2.0 }
    - { target: away, hold_s: 0.6 }
selections: 100
