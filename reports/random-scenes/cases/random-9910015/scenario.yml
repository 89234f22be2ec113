# generated from seed 9910015
name: random-9910015
description: generated from seed 9910015
seed: 9910015
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.1134083869157234
    - 0.03212383119300982
    - 0.4423468775010447
    look_at:
    - 0.6909596828479919
    - 0.06825988925752605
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
      - 0.1891427748456903
      - -0.1488053644385291
      - 0.49069130821286655
      target:
      - 0.5484212466730468
      - 0.05077007037923428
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
