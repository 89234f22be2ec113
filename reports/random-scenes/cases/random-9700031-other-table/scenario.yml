# generated from seed 9700031; the robot sees another table
name: random-9700031-other-table
description: generated from seed 9700031; the robot sees another table
seed: 9700031
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.1108106218276547
    - 0.27696701844464167
    - 0.40325959969976694
    look_at:
    - 0.6426811585688853
    - 0.06444458609120679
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
      - 0.14565896529044892
      - -0.04546500342982779
      - 0.43495898904195
      target:
      - 0.6569004917911484
      - -0.05364766397740743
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
  looped: true
selections: 20
