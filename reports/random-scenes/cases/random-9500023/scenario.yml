# generated from seed 9500023
name: random-9500023
description: generated from seed 9500023
seed: 9500023
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.018023096257374055
    - 0.006210319409705345
    - 0.44007686819232006
    look_at:
    - 0.6928101362148398
    - 0.0995494285718399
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
      - 0.06214396390806009
      - -0.15732099437075364
      - 0.410629331792672
      target:
      - 0.5769396965694872
      - 0.028598340070879164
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
