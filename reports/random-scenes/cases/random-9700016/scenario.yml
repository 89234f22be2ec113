# generated from seed 9700016
name: random-9700016
description: generated from seed 9700016
seed: 9700016
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - -0.03238313524367359
    - 0.227673855690801
    - 0.48470164545035216
    look_at:
    - 0.6207337326962294
    - -0.07332703893405357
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
      - 0.07796949529708756
      - -0.1360268001798236
      - 0.45048442061782445
      target:
      - 0.6099439968749808
      - 0.004626451380110391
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
