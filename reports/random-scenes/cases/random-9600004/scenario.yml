# generated from seed 9600004
name: random-9600004
description: generated from seed 9600004
seed: 9600004
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.09225645866184899
    - -0.2872650867511384
    - 0.435382557845499
    look_at:
    - 0.6470594323192631
    - 0.0930533603178818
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
      - 0.16494256202563184
      - -0.042375575817507366
      - 0.5081307299155721
      target:
      - 0.5952884454919953
      - -0.10976396455982897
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
  - target: pictogram:o3
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  - target: pictogram:o4
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
