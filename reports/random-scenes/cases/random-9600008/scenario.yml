# generated from seed 9600008
name: random-9600008
description: generated from seed 9600008
seed: 9600008
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.07647343802645233
    - -0.2139452663649678
    - 0.5495495614614185
    look_at:
    - 0.594273507042772
    - -0.11969104547585133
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
      - 0.09740415006987584
      - -0.09861489081562375
      - 0.5056746163539374
      target:
      - 0.6098864598662568
      - 0.05093772369183028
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
  - target: pictogram:o2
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
  - target: pictogram:o6
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
