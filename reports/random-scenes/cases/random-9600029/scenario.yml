# generated from seed 9600029
name: random-9600029
description: generated from seed 9600029
seed: 9600029
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - -0.015880217924545928
    - -0.04582518947905828
    - 0.4859339643987264
    look_at:
    - 0.6967008397138063
    - 0.11907113849928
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
      - 0.12359378508278566
      - 0.179926912264813
      - 0.5037556195503421
      target:
      - 0.6114988640332012
      - -0.06315914289967337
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
