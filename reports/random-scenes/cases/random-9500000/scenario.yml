# generated from seed 9500000
name: random-9500000
description: generated from seed 9500000
seed: 9500000
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.04059422896726178
    - -0.32752720526579104
    - 0.5524886032096528
    look_at:
    - 0.6803384567762991
    - -0.10852853861987136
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
      - 0.07745740794692137
      - 0.12347034254607187
      - 0.5471242642366128
      target:
      - 0.5885472606563653
      - -0.04366745847698446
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
  - target: pictogram:o3
    hold_s: 2.0
  - target: away
    hold_s: 0.6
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
