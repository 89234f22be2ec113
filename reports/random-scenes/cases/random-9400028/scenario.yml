# generated from seed 9400028
name: random-9400028
description: generated from seed 9400028
seed: 9400028
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.1066777937667905
    - 0.2337168813679147
    - 0.384694414511553
    look_at:
    - 0.5533822862553525
    - 0.04609194796312477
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
      - 0.13922086051219032
      - 0.13267680347382377
      - 0.443576615615237
      target:
      - 0.6614356441728503
      - -0.05355257933924512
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
  - target: pictogram:o1
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
