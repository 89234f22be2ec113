# generated from seed 9600001
name: random-9600001
description: generated from seed 9600001
seed: 9600001
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.01319877986852551
    - 0.03233251256148245
    - 0.4542389220929707
    look_at:
    - 0.6942490317001033
    - -0.0891057935077794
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
      - 0.08010011613106185
      - -0.020230018605733757
      - 0.37091924241924645
      target:
      - 0.6309547130811409
      - 0.0104632777316849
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
  - target: pictogram:o5
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
