# generated from seed 9600014
name: random-9600014
description: generated from seed 9600014
seed: 9600014
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - -0.02167425694290272
    - 0.3229260153482084
    - 0.5122651558310749
    look_at:
    - 0.6730676740664604
    - -0.0012317798269703972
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
      - 0.12529029816252935
      - -0.19502318677519206
      - 0.44980856149758874
      target:
      - 0.6998917377854008
      - 0.02889829552982251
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
  - target: pictogram:o4
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
