# generated from seed 9400004
name: random-9400004
description: generated from seed 9400004
seed: 9400004
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.034403096872902814
    - -0.34745296626768407
    - 0.43258706559029586
    look_at:
    - 0.5451602277035864
    - -0.06513277319347009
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
      - 0.07757917324407398
      - -0.1342701985981
      - 0.5176547982467816
      target:
      - 0.6752906660813413
      - 0.04380300533756881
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
  - target: pictogram:o6
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
