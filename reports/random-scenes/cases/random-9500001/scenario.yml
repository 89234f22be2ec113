# generated from seed 9500001
name: random-9500001
description: generated from seed 9500001
seed: 9500001
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.09542694066916717
    - 0.34995040288447044
    - 0.430897815166917
    look_at:
    - 0.5895366868599347
    - -0.020072643869673876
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
      - 0.15552563445143774
      - -0.06195175336956568
      - 0.5187980499013873
      target:
      - 0.6261517417312783
      - 0.03609102024036748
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
