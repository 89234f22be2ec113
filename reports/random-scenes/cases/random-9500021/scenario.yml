# generated from seed 9500021
name: random-9500021
description: generated from seed 9500021
seed: 9500021
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - -0.02682985614973688
    - 0.1134612333404002
    - 0.38348269539764956
    look_at:
    - 0.5871090181753646
    - 0.006160341564260902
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
      - 0.05179487688498992
      - 0.0019880336204657623
      - 0.5264857718972025
      target:
      - 0.6851841648791768
      - 0.08440065719594778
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
  looped: true
selections: 20
