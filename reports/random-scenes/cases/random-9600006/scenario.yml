# generated from seed 9600006
name: random-9600006
description: generated from seed 9600006
seed: 9600006
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - -0.024341954147978465
    - 0.33748722402028275
    - 0.5209423688641346
    look_at:
    - 0.6431881909263287
    - -0.06176341380358517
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
      - 0.10527728103284696
      - 0.013597340151401294
      - 0.4912577571290084
      target:
      - 0.5447997124248423
      - 0.01765770136642339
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
  - target: pictogram:o6
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
