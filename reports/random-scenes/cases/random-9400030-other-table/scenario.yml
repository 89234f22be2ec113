# generated from seed 9400030; the robot sees another table
name: random-9400030-other-table
description: generated from seed 9400030; the robot sees another table
seed: 9400030
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.046300733823304366
    - 0.3429075247181017
    - 0.5114008436524169
    look_at:
    - 0.6672709611252396
    - 0.11685970310421492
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
      - 0.12525208368114982
      - 0.08357438854193583
      - 0.4108840571791595
      target:
      - 0.6958798028329958
      - -0.11188451658917406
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
  - target: pictogram:o0
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  - target: pictogram:o1
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
