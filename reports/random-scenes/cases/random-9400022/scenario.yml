# generated from seed 9400022
name: random-9400022
description: generated from seed 9400022
seed: 9400022
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.07652363101854391
    - -0.29742559935726065
    - 0.4176662549366638
    look_at:
    - 0.5750481942764382
    - 0.02478317305025579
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
      - 0.055301692540159375
      - 0.18196811237690963
      - 0.4330366958434474
      target:
      - 0.6124298453187718
      - -0.05541394627382877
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
