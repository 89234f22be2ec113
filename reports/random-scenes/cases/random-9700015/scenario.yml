# generated from seed 9700015
name: random-9700015
description: generated from seed 9700015
seed: 9700015
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.08606612728418454
    - 0.11219916314873085
    - 0.5021828270123871
    look_at:
    - 0.5924155474755218
    - 0.03256094659800013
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
      - 0.1608339540416895
      - -0.07439838612350372
      - 0.5184391953155391
      target:
      - 0.5548012768383571
      - -0.1171223353386374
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
