# generated from seed 9500032; the robot sees another table
name: random-9500032-other-table
description: generated from seed 9500032; the robot sees another table
seed: 9500032
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.07788788390683994
    - -0.16259570526811862
    - 0.4510730634152523
    look_at:
    - 0.6407379182164736
    - -0.05663614894155447
    - 0.02
    sway_deg: 1.0
    sway_hz: 0.3
  camera: pupil-core-world-1280x720
robot:
  scene: robot.yml
  pictograms: true
  camera: d455-640x480
  arm:
    camera_look_at:
      eye:
      - 0.1430367006871954
      - -0.0707995411971587
      - 0.5267689595190472
      target:
      - 0.6924790306678207
      - -0.047684875000963634
      - 0.0
  hand_eye:
    translation:
    - 0.0
    - 0.032
    - 0.058
    rpy_deg:
    - 0.0
    - 0.0
    - -90.0
gaze:
  bias_deg: 0.55
  jitter_deg: 0.1
  confidence: 0.95
  looks:
  - target: pictogram:o2
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  - target: pictogram:o3
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
