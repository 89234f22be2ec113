# generated from seed 9900031; the robot sees another table
name: random-9900031-other-table
description: generated from seed 9900031; the robot sees another table
seed: 9900031
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.06143177451956609
    - 0.2346786780531489
    - 0.43246447567801055
    look_at:
    - 0.6244757268265121
    - 0.09787065817764798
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
      - 0.06328610168726635
      - 0.08624370877028714
      - 0.40274695859585335
      target:
      - 0.5423502078531475
      - 0.09421223686115021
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
  looped: true
selections: 20
