# generated from seed 9600007
name: random-9600007
description: generated from seed 9600007
seed: 9600007
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.056147068938532385
    - -0.2020656244521061
    - 0.4157824462977
    look_at:
    - 0.5452159613649125
    - 0.033479925433448715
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
      - 0.11506837730212208
      - 0.07603732438295774
      - 0.5144689356774609
      target:
      - 0.603592991809601
      - 0.10981068284453166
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
  - target: pictogram:o4
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
