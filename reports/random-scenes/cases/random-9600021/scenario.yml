# generated from seed 9600021
name: random-9600021
description: generated from seed 9600021
seed: 9600021
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.03174679592889321
    - -0.2246688536155988
    - 0.4947919265627698
    look_at:
    - 0.598165055166292
    - 0.09844744499143682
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
      - 0.19988101313112094
      - 0.10594295676288717
      - 0.4814555514921466
      target:
      - 0.6133834149746096
      - 0.006857912705056035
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
