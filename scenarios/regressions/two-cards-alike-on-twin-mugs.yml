# From the random-scene range random-scenes-seen-6 (seed 9700011, read for
# its refusals): two identical white mugs (o0, o2), each with a drink card
# the robot sees; their surrounds' colours lie within the card margin of
# each other. The texture around each card, rectified by its frame, tells
# which one the user looked at.
name: two-cards-alike-on-twin-mugs
description: "drink on two identical white mugs, both cards seen by the robot"
seed: 9700011
catalog: ../../config/tasks.yml
objects: ../../scenes/objects.yml
pictogram_tasks: {}
user:
  scene: two-cards-alike-on-twin-mugs.scene.yml
  head:
    eye:
    - 0.06768466579988087
    - -0.24039973670419634
    - 0.5435739425943824
    look_at:
    - 0.6332132574746239
    - 0.10358007666508806
    - 0.02
    sway_deg: 1.0
    sway_hz: 0.3
  camera: pupil-core-world-1280x720
robot:
  scene: two-cards-alike-on-twin-mugs.scene.yml
  pictograms: true
  camera: d455-640x480
  arm:
    camera_look_at:
      eye:
      - 0.1319030049303368
      - -0.04843942010985919
      - 0.4253421408222409
      target:
      - 0.5746249761243238
      - -0.031818312618084724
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
  - target: pictogram:o2
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  - target: pictogram:o4
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 10
