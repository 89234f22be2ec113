# generated from seed 9800020
name: random-9800020
description: generated from seed 9800020
seed: 9800020
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.010138877776357295
    - -0.06818583173979553
    - 0.42592064310501654
    look_at:
    - 0.5983685719688238
    - 0.09438364145715072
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
      - 0.18023405686275784
      - -0.11799717589908605
      - 0.48369694863138823
      target:
      - 0.6649677325835444
      - 0.08195186006335745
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
