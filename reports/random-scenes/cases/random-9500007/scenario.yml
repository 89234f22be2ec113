# generated from seed 9500007
name: random-9500007
description: generated from seed 9500007
seed: 9500007
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.11602643565889477
    - -0.02974245049572133
    - 0.4092096267389707
    look_at:
    - 0.6375910755785126
    - 0.10394131198510587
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
      - 0.061635979170411845
      - 0.1425551464049572
      - 0.5176282691032428
      target:
      - 0.6034343133059561
      - -0.054741655335197786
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
