# The second stop, which needs no card: SU1's table; the user looks at the
# cup's drink card (a goal starts), then shuts their eyes for 2.5 s while
# the arm works. Eyes shut for the gaze cursor's eyes_closed_stop_s (1.5 s)
# must cancel that very goal. Run by tests/evaluation.rs (the arm takes
# long over each task).
name: eyes-closed
description: "drink on the cup, then the eyes shut while the arm works"
seed: 108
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
    - { target: closed, hold_s: 2.5 }
    - { target: away, hold_s: 3.0 }
selections: 1
