# From the random-scene report range as it was (seed 9800004, now random-scenes-seen-7),
# 2026-12-24: a hairbrush (o7) and a book (o3) both carry a "place" card.
# A look at the hairbrush's card was chosen by the book's card, found by its
# frame with the cutout's pictogram and a passing surround, while the
# hairbrush's own card faces the robot too poorly (face 0.17-0.35) to be its
# rival; the cutout's matches verified on the hairbrush (33 inliers, the
# book 7) and placed the card on its card. Only the localizer refused it.
name: a-card-alike-seen-too-poorly
description: "two place cards, the one looked at seen too poorly by the robot"
seed: 9800004
catalog: ../../config/tasks.yml
objects: ../../scenes/objects.yml
pictogram_tasks: {}
user:
  scene: a-card-alike-seen-too-poorly.scene.yml
  head:
    eye:
    - 0.016139213797500232
    - 0.027968688772787575
    - 0.48189687763367706
    look_at:
    - 0.645864189281713
    - 0.11618679859419057
    - 0.02
    sway_deg: 1.0
    sway_hz: 0.3
  camera: pupil-core-world-1280x720
robot:
  scene: a-card-alike-seen-too-poorly.scene.yml
  pictograms: true
  camera: d455-640x480
  arm:
    camera_look_at:
      eye:
      - 0.08642943050091456
      - 0.11551851730818863
      - 0.38909874763573776
      target:
      - 0.5971491903035202
      - -0.009375753478772925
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
  - target: pictogram:o6
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  - target: pictogram:o7
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
