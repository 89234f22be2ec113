# generated from seed 9400014
name: random-9400014
description: generated from seed 9400014
seed: 9400014
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.022236565262642574
    - 0.2271513968686274
    - 0.48273492643442784
    look_at:
    - 0.5807780029307572
    - -0.0740964623502002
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
      - 0.09753128120321866
      - 0.04255130494423326
      - 0.4841004016738154
      target:
      - 0.5521551051432818
      - 0.10935951909920785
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
