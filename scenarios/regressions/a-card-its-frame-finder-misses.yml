# A false send found on the random-scene tune range (random-scenes-seen,
# seed 9100013): the fork (o2) and a white mug (o0) both carry the pick
# card. The robot finds the mug's card by its frame but no card showing
# pick on the fork, and the mug card's surround measures 0.08-0.09 from the
# cutout of a look at the fork (chromaticity; 0.14 with lightness too), as
# near as from a look at the mug itself: looks at the fork were sent to the
# mug. The cutout's matches place the card on the fork where they verify
# (look 2, now refused); on some frames they do not (look 5: still sent to
# the mug, open; docs/matcher.md).
name: a-card-its-frame-finder-misses
description: "the pick card on a fork and on a white mug; the fork's card not found by its frame"
seed: 9100013
catalog: ../../config/tasks.yml
objects: ../../scenes/objects.yml
pictogram_tasks: {}
user:
  scene: a-card-its-frame-finder-misses.scene.yml
  head:
    eye:
    - 0.051035161577523275
    - -0.2000716044511318
    - 0.4770853035180531
    look_at:
    - 0.63071602259476
    - 0.11951461328575119
    - 0.02
    sway_deg: 1.0
    sway_hz: 0.3
  camera: pupil-core-world-1280x720
robot:
  scene: a-card-its-frame-finder-misses.scene.yml
  pictograms: true
  camera: d455-640x480
  arm:
    camera_look_at:
      eye:
      - 0.15210005504970237
      - -0.15984393846686934
      - 0.4258911797422852
      target:
      - 0.5893357439026556
      - -0.014241244762724814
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
  - target: pictogram:o2
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 10
