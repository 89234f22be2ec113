# generated from seed 9700000
name: random-9700000
description: generated from seed 9700000
seed: 9700000
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.008900605312510003
    - -0.09415877340453194
    - 0.5180240999757485
    look_at:
    - 0.5565650256840844
    - 0.0019081345263758237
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
      - 0.08917563253759775
      - -0.024505187547683327
      - 0.4722199064594894
      target:
      - 0.6070501246617942
      - 0.10167650208941784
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
