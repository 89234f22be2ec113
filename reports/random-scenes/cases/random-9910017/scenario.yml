# generated from seed 9910017
name: random-9910017
description: generated from seed 9910017
seed: 9910017
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.09177284156464564
    - -0.059864712902727546
    - 0.5146520035095468
    look_at:
    - 0.5957843681792167
    - 0.10073302384287625
    - 0.02
    sway_deg: 1.0
    sway_hz: 0.3
  camera: pupil-core-world-1280x720
robot:
  scene: user.yml
  pictograms: true
  camera: d455-640x480
  arm:
    camera_look_at:
      eye:
      - 0.10728150406365698
      - 0.04692937517877277
      - 0.4035870992347644
      target:
      - 0.5414635828450713
      - 0.0411777810688371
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
  - target: pictogram:o1
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
