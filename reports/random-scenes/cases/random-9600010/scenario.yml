# generated from seed 9600010
name: random-9600010
description: generated from seed 9600010
seed: 9600010
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.009299655899120372
    - -0.10481902779100988
    - 0.4918817530939267
    look_at:
    - 0.6236802375247935
    - 0.008333718710472143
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
      - 0.06991985348636552
      - -0.04522035567614252
      - 0.5392478994387647
      target:
      - 0.6265140324250144
      - -0.08254609651280738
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
  - target: pictogram:o2
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  - target: pictogram:o3
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  - target: pictogram:o4
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
