# generated from seed 9600011
name: random-9600011
description: generated from seed 9600011
seed: 9600011
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.11855462368104878
    - 0.017078432170756608
    - 0.46838277757785196
    look_at:
    - 0.5971126696630478
    - -0.012384393612934474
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
      - 0.09823498439909387
      - -0.16259526324781143
      - 0.5389707140847009
      target:
      - 0.6093835285165041
      - -0.08324815689501346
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
  - target: pictogram:o1
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  - target: pictogram:o4
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  - target: pictogram:o6
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  - target: pictogram:o7
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
