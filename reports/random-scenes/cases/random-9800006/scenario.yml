# generated from seed 9800006
name: random-9800006
description: generated from seed 9800006
seed: 9800006
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.11246780851299147
    - -0.04684589717605203
    - 0.47751267318439433
    look_at:
    - 0.6563755721593924
    - -0.10699399936219127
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
      - 0.1237269279394043
      - 0.06467971271322837
      - 0.3964990829594893
      target:
      - 0.6155316488475218
      - -0.046763745332336445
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
