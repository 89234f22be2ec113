# generated from seed 9600003
name: random-9600003
description: generated from seed 9600003
seed: 9600003
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.10420527926056818
    - 0.316764933246091
    - 0.4521336435018536
    look_at:
    - 0.6216342149183476
    - -0.087279580232507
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
      - 0.06286589177032617
      - 0.11191730755388046
      - 0.45795444941934105
      target:
      - 0.6758613767592251
      - -0.012592476249023307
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
  looped: true
selections: 20
