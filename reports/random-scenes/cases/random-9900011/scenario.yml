# generated from seed 9900011
name: random-9900011
description: generated from seed 9900011
seed: 9900011
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.08076224281824614
    - -0.2269901881539722
    - 0.47627426283832364
    look_at:
    - 0.6109257824568269
    - 0.016532157680883786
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
      - 0.07305530711901219
      - 0.15319166147282592
      - 0.5441897699623336
      target:
      - 0.6104363827194167
      - 0.07571617003023073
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
