# generated from seed 9910032; the robot sees another table
name: random-9910032-other-table
description: generated from seed 9910032; the robot sees another table
seed: 9910032
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.037579976606222684
    - -0.05551565017332588
    - 0.45145038790952596
    look_at:
    - 0.6889823799143552
    - 0.11111714006201429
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
      - 0.18998226494807446
      - -0.17249174649796428
      - 0.5424357030112291
      target:
      - 0.6170931291281639
      - -0.09190387955328931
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
  - target: pictogram:o4
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
