# generated from seed 9600015
name: random-9600015
description: generated from seed 9600015
seed: 9600015
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - -0.008740891354217337
    - 0.2017203944099728
    - 0.4273001124633085
    look_at:
    - 0.5456836543624191
    - -0.08017859886999176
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
      - 0.07651482382697977
      - 0.14014438134939172
      - 0.4242928730964224
      target:
      - 0.5407921596744889
      - 0.07625264507132631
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
  - target: pictogram:o4
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  - target: pictogram:o7
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
