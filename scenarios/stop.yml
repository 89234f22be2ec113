# The stop pictogram while a task runs: SU1's table with the bottle's card
# showing stop. The user looks at the cup's drink card (a goal starts), then
# at the stop card: its GoalCancel must reach the arm and halt that very
# goal. Run by tests/evaluation.rs (the arm takes long over each task).
name: stop
description: "drink on the cup, then the stop card on the bottle while the arm works"
seed: 107
catalog: ../config/tasks.yml
pictogram_tasks: { bottle-1: stop }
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
    - { target: "pictogram:bottle-1", hold_s: 2.0 }
    - { target: away, hold_s: 0.6 }
selections: 2
