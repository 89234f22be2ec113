# generated from seed 9900001
name: random-9900001
description: generated from seed 9900001
seed: 9900001
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - -0.009058721327249032
    - -0.022008063539963874
    - 0.38403432057168785
    look_at:
    - 0.5974398470709827
    - 0.021336375593491136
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
      - 0.17571812057028646
      - -0.19742138416638877
      - 0.5068249673439364
      target:
      - 0.638865921387602
      - -0.05752299700942346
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
  - target: pictogram:o2
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
