# generated from seed 9900030; the robot sees another table
name: random-9900030-other-table
description: generated from seed 9900030; the robot sees another table
seed: 9900030
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - -0.02227805821068721
    - -0.0024945802469382716
    - 0.41778897973557544
    look_at:
    - 0.6122142062870435
    - -0.08842962064718753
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
      - 0.18353613026050497
      - 0.07249250668008206
      - 0.5319521551180092
      target:
      - 0.6668810868511876
      - 0.10651629230302942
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
  - target: pictogram:o6
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
