# generated from seed 9900016
name: random-9900016
description: generated from seed 9900016
seed: 9900016
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.11282738260622373
    - 0.028134163642461685
    - 0.39400831769566247
    look_at:
    - 0.5668768620186608
    - 0.011523608088852777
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
      - 0.14361813474367277
      - 0.011179141793152242
      - 0.5071090564598019
      target:
      - 0.5913133503445634
      - -0.023297361451213888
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
