# generated from seed 9600019
name: random-9600019
description: generated from seed 9600019
seed: 9600019
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.11638803884238845
    - 0.2895929883122572
    - 0.44571949686034984
    look_at:
    - 0.5707681358228662
    - -0.11662105843823602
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
      - 0.10205469967298701
      - 0.17580200601213863
      - 0.3639177846090922
      target:
      - 0.6223582394874718
      - -0.015338073235140803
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
