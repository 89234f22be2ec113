# generated from seed 9600005
name: random-9600005
description: generated from seed 9600005
seed: 9600005
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.031881291695064956
    - 0.14810760423815017
    - 0.4931039220519967
    look_at:
    - 0.5418691775372653
    - -0.014130716503798477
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
      - 0.16029681510079885
      - 0.18260075310811114
      - 0.38177519634133467
      target:
      - 0.6248329425209261
      - 0.017832669436144616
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
  - target: pictogram:o5
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
