# generated from seed 9600002
name: random-9600002
description: generated from seed 9600002
seed: 9600002
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.05271345696586037
    - -0.28828300320137057
    - 0.4778541642921374
    look_at:
    - 0.6110607397148632
    - -0.00739802118668012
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
      - 0.15951047380974895
      - 0.17871826677078184
      - 0.38721138796300886
      target:
      - 0.623069908811586
      - -0.09173181882447021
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
  looped: true
selections: 20
