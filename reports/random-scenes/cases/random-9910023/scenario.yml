# generated from seed 9910023
name: random-9910023
description: generated from seed 9910023
seed: 9910023
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - -0.014404898143363869
    - 0.26116689191141806
    - 0.38234314413877213
    look_at:
    - 0.6806144773918851
    - -0.06637604817589324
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
      - 0.05446644043074076
      - -0.17613342985458136
      - 0.5343984787132552
      target:
      - 0.6596094261463821
      - -0.04830167973004629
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
  - target: pictogram:o6
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
