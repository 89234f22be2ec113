# generated from seed 9500003
name: random-9500003
description: generated from seed 9500003
seed: 9500003
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.10423924604652
    - -0.2666272239091993
    - 0.5148160024590155
    look_at:
    - 0.5957774959959958
    - 0.07767602496147255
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
      - 0.19935166102215024
      - 0.007385664775947376
      - 0.3988566438596769
      target:
      - 0.6984128230663841
      - -0.10639419800861352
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
