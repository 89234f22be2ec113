# generated from seed 9600000
name: random-9600000
description: generated from seed 9600000
seed: 9600000
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.11608725337334987
    - 0.12286967105815788
    - 0.49549543255880024
    look_at:
    - 0.5604646303003268
    - -0.004876972211620784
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
      - 0.12343619424741402
      - -0.19092776550450719
      - 0.46697019038890286
      target:
      - 0.6759800158333885
      - 0.005418290469581338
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
  - target: pictogram:o3
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
