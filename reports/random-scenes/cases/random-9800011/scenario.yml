# generated from seed 9800011
name: random-9800011
description: generated from seed 9800011
seed: 9800011
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.0502031021372871
    - -0.10569485691513963
    - 0.41868833110286957
    look_at:
    - 0.6215104914225354
    - 0.05930223613750843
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
      - 0.09709559163914892
      - -0.08377995712661584
      - 0.4393402284565956
      target:
      - 0.6011341940205271
      - 0.005564850678640487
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
