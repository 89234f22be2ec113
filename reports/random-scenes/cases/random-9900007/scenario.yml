# generated from seed 9900007
name: random-9900007
description: generated from seed 9900007
seed: 9900007
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - -0.012033946128636869
    - -0.32359734329093154
    - 0.5286348161879848
    look_at:
    - 0.5542439336072603
    - 0.10993736113589331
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
      - 0.11337809700711501
      - -0.10287958247394134
      - 0.5266636871654196
      target:
      - 0.6497040664837445
      - 0.06454183670904395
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
