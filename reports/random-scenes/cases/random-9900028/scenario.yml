# generated from seed 9900028
name: random-9900028
description: generated from seed 9900028
seed: 9900028
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.09303770534349008
    - 0.1841039738763698
    - 0.5260217114969524
    look_at:
    - 0.6084333632638376
    - -0.07613223881264317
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
      - 0.12959178418882222
      - -0.198910694664289
      - 0.3540074445086068
      target:
      - 0.6467639719691262
      - 0.06802407111053599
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
