# generated from seed 9300007
name: random-9300007
description: generated from seed 9300007
seed: 9300007
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - -0.021617128517616848
    - 0.23806494144999435
    - 0.5249981820562152
    look_at:
    - 0.6765744074702702
    - 0.09405650826742284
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
      - 0.18917605421640432
      - 0.07797000917598063
      - 0.5130007335152549
      target:
      - 0.6929050483852746
      - -0.05299914587250809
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
  - target: pictogram:o7
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
