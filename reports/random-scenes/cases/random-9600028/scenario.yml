# generated from seed 9600028
name: random-9600028
description: generated from seed 9600028
seed: 9600028
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.07512386933992028
    - -0.05130956661796743
    - 0.5422274178710498
    look_at:
    - 0.6824710106538743
    - 0.10547959135636517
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
      - 0.06955155975350287
      - 0.11185703557611443
      - 0.4608355351316175
      target:
      - 0.6977336327661924
      - -0.04345291586532314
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
  - target: pictogram:o5
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
