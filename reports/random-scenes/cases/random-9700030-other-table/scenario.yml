# generated from seed 9700030; the robot sees another table
name: random-9700030-other-table
description: generated from seed 9700030; the robot sees another table
seed: 9700030
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.1071476037065406
    - -0.11282144608039282
    - 0.515037133353334
    look_at:
    - 0.5917689995645004
    - 0.07613327159093697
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
      - 0.17368778564420767
      - -0.010551886574967917
      - 0.3669965535955748
      target:
      - 0.5683524754757214
      - -0.00024365787931941718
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
  - target: pictogram:o3
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
