# generated from seed 9600024
name: random-9600024
description: generated from seed 9600024
seed: 9600024
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.013337963148295148
    - -0.22673110116123188
    - 0.5000354667044645
    look_at:
    - 0.6447272829898452
    - -0.03617656703310651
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
      - 0.10494746002953546
      - 0.031229417261569636
      - 0.45724085995675434
      target:
      - 0.6370008158829863
      - 0.07508909449942147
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
  - target: pictogram:o3
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
