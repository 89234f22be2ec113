# generated from seed 9600030; the robot sees another table
name: random-9600030-other-table
description: generated from seed 9600030; the robot sees another table
seed: 9600030
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.09425034943500298
    - -0.05467717346256412
    - 0.49910778657642846
    look_at:
    - 0.620349051956745
    - 0.029700406529190843
    - 0.02
    sway_deg: 1.0
    sway_hz: 0.3
  camera: pupil-core-world-1280x720
robot:
  scene: robot.yml
  pictograms: true
  camera: d455-640x480
  arm:
    camera_look_at:
      eye:
      - 0.06302803350510872
      - -0.03375038072553105
      - 0.42699809178994347
      target:
      - 0.6414530238370161
      - -0.030578889678365334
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
  - target: pictogram:o3
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  - target: pictogram:o5
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
