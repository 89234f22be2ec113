# generated from seed 9600032; the robot sees another table
name: random-9600032-other-table
description: generated from seed 9600032; the robot sees another table
seed: 9600032
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - -0.0023429862439780305
    - -0.10639488091893548
    - 0.42164323626169303
    look_at:
    - 0.6101962817360989
    - -0.06548300154496824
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
      - 0.11771878815033343
      - 0.07222404776749886
      - 0.4765450365725284
      target:
      - 0.6490228573765304
      - 0.06882784489387281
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
