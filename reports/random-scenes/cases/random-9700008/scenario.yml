# generated from seed 9700008
name: random-9700008
description: generated from seed 9700008
seed: 9700008
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.10428877117952769
    - 0.302550970090919
    - 0.49823076700276697
    look_at:
    - 0.6941860087533716
    - 0.07544047398508852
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
      - 0.15410348948761715
      - 0.09907446129151165
      - 0.5349040287796423
      target:
      - 0.6872421181677151
      - 0.08907559756822533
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
  - target: pictogram:o3
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
