# From the random-scene report range as it was (seed 9900004, now random-scenes-seen-8),
# 2026-12-25, with only the looks at the tea box (o3): its "place" card is
# hidden from the robot behind the lamp; the water bottle (o0) beside it
# carries a "place" card alike that the robot sees. With a card in doubt
# only over a surround of 0.30, 5 of 10 looks at the tea box were sent to
# the bottle: two at 0.29, three at 0.35-0.36 "confirmed" by 6-7 inliers
# on the bottle whose homography placed the card looked at nowhere a card
# could be.
name: a-card-alike-beside-the-hidden-one-looked-at
description: "a place card on a tea box hidden from the robot, a water bottle carrying one alike"
seed: 9900004
catalog: ../../config/tasks.yml
objects: ../../scenes/objects.yml
pictogram_tasks: {}
user:
  scene: a-card-alike-beside-the-hidden-one-looked-at.scene.yml
  head:
    eye:
    - 0.08861155178968184
    - 0.15417924233010905
    - 0.559719459826372
    look_at:
    - 0.6208161958865914
    - 0.022063924450068967
    - 0.02
    sway_deg: 1.0
    sway_hz: 0.3
  camera: pupil-core-world-1280x720
robot:
  scene: a-card-alike-beside-the-hidden-one-looked-at.scene.yml
  pictograms: true
  camera: d455-640x480
  arm:
    camera_look_at:
      eye:
      - 0.14392156752863877
      - 0.013778922233432217
      - 0.5077199726031162
      target:
      - 0.6399151078561385
      - 0.04296062481745022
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
  looped: true
selections: 10
