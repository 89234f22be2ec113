# generated from seed 9400015
name: random-9400015
description: generated from seed 9400015
seed: 9400015
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.04518506309163202
    - -0.06566990006255813
    - 0.5251984634217659
    look_at:
    - 0.6453115355746541
    - -0.06416988969112067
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
      - 0.1093403679790177
      - 0.11124574937367554
      - 0.5051459362397835
      target:
      - 0.5529611938847585
      - 0.10924304442546287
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
