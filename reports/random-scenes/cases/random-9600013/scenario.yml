# generated from seed 9600013
name: random-9600013
description: generated from seed 9600013
seed: 9600013
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.05144457799220248
    - -0.2839601947169962
    - 0.4668642577740356
    look_at:
    - 0.5573999865080872
    - 0.055470965498162106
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
      - 0.1815260462867873
      - -0.13993996862347374
      - 0.3798154150235434
      target:
      - 0.6464407939985454
      - -0.1048325176174251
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
  - target: pictogram:o5
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
