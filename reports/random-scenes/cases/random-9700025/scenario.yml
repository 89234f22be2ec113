# generated from seed 9700025
name: random-9700025
description: generated from seed 9700025
seed: 9700025
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.10943196303927367
    - -0.18399091116636762
    - 0.4035484162695271
    look_at:
    - 0.6359612269474474
    - 0.05634892812652492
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
      - 0.15595547475211902
      - 0.19499509453885439
      - 0.4000920333944646
      target:
      - 0.6062473412933159
      - -0.07339094480879546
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
