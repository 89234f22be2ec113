# From the random-scene range random-scenes-seen-6 (seed 9700024, read for
# its false sends): the place card on a white mug (o1), at the mug's right
# edge and seen nearly edge-on by the robot; a juice bottle (o3) beside and
# behind it, its own card showing hand-over. In the robot's view the card
# lies on the mug's box and the bottle's alike (the bottle's box covers a
# little more of it): a look at the mug was sent to the bottle.
name: a-card-on-two-boxes-alike
description: "place on a white mug, its card inside a juice bottle's box too"
seed: 9700024
catalog: ../../config/tasks.yml
objects: ../../scenes/objects.yml
pictogram_tasks: {}
user:
  scene: a-card-on-two-boxes-alike.scene.yml
  head:
    eye:
    - 0.04106821123630411
    - 0.14602315428894858
    - 0.40548016865455083
    look_at:
    - 0.6453896227496968
    - -0.08277658937096674
    - 0.02
    sway_deg: 1.0
    sway_hz: 0.3
  camera: pupil-core-world-1280x720
robot:
  scene: a-card-on-two-boxes-alike.scene.yml
  pictograms: true
  camera: d455-640x480
  arm:
    camera_look_at:
      eye:
      - 0.10157005967232967
      - 0.1481004077137178
      - 0.4040522392970437
      target:
      - 0.6701987629954057
      - 0.01821571437552602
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
  - target: pictogram:o3
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  - target: pictogram:o6
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
