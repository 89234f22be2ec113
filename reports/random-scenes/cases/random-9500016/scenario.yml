# generated from seed 9500016
name: random-9500016
description: generated from seed 9500016
seed: 9500016
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.0858015652936006
    - 0.2710089701292566
    - 0.3910462661604914
    look_at:
    - 0.6634866370470441
    - -0.05285481581171639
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
      - 0.11244507237052634
      - -0.18185624285989369
      - 0.3658546244167956
      target:
      - 0.6826721531056792
      - 0.06810774969224201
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
  - target: pictogram:o3
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
