# generated from seed 9600022
name: random-9600022
description: generated from seed 9600022
seed: 9600022
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.09871377518263334
    - 0.31836538780188406
    - 0.5022001159470459
    look_at:
    - 0.6006671087395337
    - 0.05557743516124708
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
      - 0.0657378937444007
      - 0.13716116583615412
      - 0.45519436079883724
      target:
      - 0.5947615087823922
      - -0.014093006676522316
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
  - target: pictogram:o2
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
