# generated from seed 9600017
name: random-9600017
description: generated from seed 9600017
seed: 9600017
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.11989245769305971
    - -0.01568288746641955
    - 0.5331181722693104
    look_at:
    - 0.6011956624719922
    - -0.09177878070408653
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
      - 0.1998791915530303
      - -0.009317731247984712
      - 0.36031642611614495
      target:
      - 0.6643190738409777
      - -0.00048655547303864954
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
