# generated from seed 9400031; the robot sees another table
name: random-9400031-other-table
description: generated from seed 9400031; the robot sees another table
seed: 9400031
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.09086198789096327
    - 0.30501041281761276
    - 0.4916364916985315
    look_at:
    - 0.5697635003820295
    - -0.0653952488544284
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
      - 0.09465552973564365
      - 0.10356236323234652
      - 0.4388078310083994
      target:
      - 0.6292806655762099
      - -0.10275803832406133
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
  - target: pictogram:o2
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  - target: pictogram:o5
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  - target: pictogram:o6
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  - target: pictogram:o7
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
