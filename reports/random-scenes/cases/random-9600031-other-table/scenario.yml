# generated from seed 9600031; the robot sees another table
name: random-9600031-other-table
description: generated from seed 9600031; the robot sees another table
seed: 9600031
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.11732905336614356
    - -0.1677621256292858
    - 0.5359324603935933
    look_at:
    - 0.5867827539994709
    - 0.0316016356874152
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
      - 0.14088020082190472
      - -0.11827406877302682
      - 0.37832933767081744
      target:
      - 0.6331382455871852
      - -0.032631284820432094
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
  - target: pictogram:o5
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  - target: pictogram:o6
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
