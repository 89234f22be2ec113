# generated from seed 9600025
name: random-9600025
description: generated from seed 9600025
seed: 9600025
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - -0.026854317450723624
    - -0.32328411992469497
    - 0.5222026922857542
    look_at:
    - 0.6561098591394536
    - -0.10313682157731294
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
      - 0.08801268852783645
      - -0.14191077968800947
      - 0.43673233156557
      target:
      - 0.6356462166996979
      - 0.030580224035228837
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
  - target: pictogram:o2
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
