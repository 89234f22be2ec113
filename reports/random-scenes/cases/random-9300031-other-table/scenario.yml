# generated from seed 9300031; the robot sees another table
name: random-9300031-other-table
description: generated from seed 9300031; the robot sees another table
seed: 9300031
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.0070429034443964325
    - -0.014901478534287027
    - 0.4032323477591161
    look_at:
    - 0.5661582520624906
    - -0.0915918127736219
    - 0.02
    sway_deg: 1.0
    sway_hz: 0.3
  camera: pupil-core-world-1280x720
robot:
  scene: robot.yml
  pictograms: true
  camera: d455-640x480
  arm:
    camera_look_at:
      eye:
      - 0.07877970579556115
      - -0.16272004786196081
      - 0.41372683643831976
      target:
      - 0.5736243598965183
      - 0.07720298219732835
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
  - target: pictogram:o3
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
