# generated from seed 9800032; the robot sees another table
name: random-9800032-other-table
description: generated from seed 9800032; the robot sees another table
seed: 9800032
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.11476003345541154
    - 0.314590321340694
    - 0.4885235895959076
    look_at:
    - 0.6720472293883115
    - -0.10686893822286711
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
      - 0.19870658107185596
      - 0.17369363052735248
      - 0.43569223693946163
      target:
      - 0.6221318953907061
      - 0.0029796476556805396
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
