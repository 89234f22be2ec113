# generated from seed 9300008
name: random-9300008
description: generated from seed 9300008
seed: 9300008
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.10160143896739394
    - -0.17098639809665772
    - 0.5393160851846914
    look_at:
    - 0.5857106085061791
    - 0.09866295862092919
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
      - 0.13070945755627483
      - 0.06073615980818747
      - 0.4951965302915414
      target:
      - 0.579558673704658
      - 0.052762602002243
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
