# generated from seed 9910008
name: random-9910008
description: generated from seed 9910008
seed: 9910008
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.054998397447357
    - 0.07236952412353415
    - 0.5261807485006946
    look_at:
    - 0.6045520931572447
    - -0.020504138371532768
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
      - 0.17860249968342734
      - 0.08559982895756069
      - 0.544844826389518
      target:
      - 0.6732844453599933
      - -0.09757142191212263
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
