# generated from seed 9400013
name: random-9400013
description: generated from seed 9400013
seed: 9400013
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.10594049912572588
    - 0.25654375314470157
    - 0.4870124604227927
    look_at:
    - 0.6864956895938028
    - 0.06490994809715897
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
      - 0.13870201695505452
      - -0.199337866462926
      - 0.4329445053267599
      target:
      - 0.5777038587100025
      - 0.061948948007791965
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
