# generated from seed 9500031; the robot sees another table
name: random-9500031-other-table
description: generated from seed 9500031; the robot sees another table
seed: 9500031
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.08173311341943891
    - -0.2473277943659135
    - 0.49364103555984884
    look_at:
    - 0.5734030687917175
    - -0.09566443285449791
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
      - 0.1630744175056939
      - -0.14717017159043363
      - 0.457263537310581
      target:
      - 0.6130942574040308
      - 0.10017321538628432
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
  - target: pictogram:o3
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  - target: pictogram:o4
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
