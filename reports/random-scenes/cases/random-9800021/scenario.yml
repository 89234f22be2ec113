# generated from seed 9800021
name: random-9800021
description: generated from seed 9800021
seed: 9800021
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.049724413807564566
    - 0.007441043690456617
    - 0.4415652778075406
    look_at:
    - 0.5938152269377397
    - 0.0296940889418221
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
      - 0.1201045903466581
      - 0.15293666306619053
      - 0.36330607776646584
      target:
      - 0.5435309303388101
      - 0.07106662640062356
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
  looped: true
selections: 20
