# generated from seed 9900003
name: random-9900003
description: generated from seed 9900003
seed: 9900003
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.10485600898577356
    - 0.07961795541341388
    - 0.537611279005054
    look_at:
    - 0.6697695534850344
    - -0.07625083914385775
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
      - 0.11952533006974812
      - 0.1770891344557719
      - 0.4702256820216506
      target:
      - 0.5945435360931336
      - 0.11272797802772372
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
