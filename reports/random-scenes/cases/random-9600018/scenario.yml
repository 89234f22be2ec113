# generated from seed 9600018
name: random-9600018
description: generated from seed 9600018
seed: 9600018
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.011220308163259578
    - 0.19239190665996841
    - 0.42777625104996286
    look_at:
    - 0.6960936043941145
    - 0.11592014071155277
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
      - 0.1620184358719582
      - -0.15456908494058785
      - 0.5221488071226782
      target:
      - 0.5649340174133133
      - 0.050352618386755615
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
  - target: pictogram:o2
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
