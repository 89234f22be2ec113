# From the random-scene range random-scenes-seen-6 (seed 9700006, read for
# its refusals): two identical lamps (o0, o4), each with a switch-light
# card the robot sees about as large; their surrounds are within the card
# margin of each other. Only the lamps' own features tell which one the
# user looked at.
name: two-cards-alike-on-twin-lamps
description: "switch-light on two identical lamps, both cards seen by the robot"
seed: 9700006
catalog: ../../config/tasks.yml
objects: ../../scenes/objects.yml
pictogram_tasks: {}
user:
  scene: two-cards-alike-on-twin-lamps.scene.yml
  head:
    eye:
    - 0.07736841002040452
    - 0.1978475143836924
    - 0.4828941707924531
    look_at:
    - 0.6099790478928604
    - 0.007022721948735572
    - 0.02
    sway_deg: 1.0
    sway_hz: 0.3
  camera: pupil-core-world-1280x720
robot:
  scene: two-cards-alike-on-twin-lamps.scene.yml
  pictograms: true
  camera: d455-640x480
  arm:
    camera_look_at:
      eye:
      - 0.1178300174394318
      - 0.19543255431415424
      - 0.47470003608831624
      target:
      - 0.5889789159915253
      - 0.03083866208194544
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
  - target: pictogram:o1
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  - target: pictogram:o4
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 10
