# generated from seed 9900014
name: random-9900014
description: generated from seed 9900014
seed: 9900014
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.07264991498475297
    - -0.2161403538265978
    - 0.5465438514524157
    look_at:
    - 0.6153776636305833
    - 0.05728474845680315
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
      - 0.06368860780440642
      - -0.12400795907094136
      - 0.4248330776949361
      target:
      - 0.630398746415589
      - 0.077352070683494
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
