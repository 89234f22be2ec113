# generated from seed 9800018
name: random-9800018
description: generated from seed 9800018
seed: 9800018
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.08084356102013456
    - 0.26597567164991465
    - 0.403473242546184
    look_at:
    - 0.6179385010105375
    - -0.11627002364130361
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
      - 0.1418556763585193
      - -0.03002314337728268
      - 0.3546021507263184
      target:
      - 0.6961103444201601
      - -0.11250699198333311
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
