# generated from seed 9600012
name: random-9600012
description: generated from seed 9600012
seed: 9600012
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.07351425554910558
    - -0.29255459188900457
    - 0.44202147669371866
    look_at:
    - 0.6094456948733992
    - 0.030462930563671387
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
      - 0.1334174770709713
      - 0.0956380812454733
      - 0.5094811388440339
      target:
      - 0.5538333933048467
      - -0.04630475391847033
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
  - target: pictogram:o3
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
