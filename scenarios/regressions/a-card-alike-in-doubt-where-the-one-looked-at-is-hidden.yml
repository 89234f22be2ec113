# From the random-scene report range as it was (seed 9900029, now random-scenes-seen-8),
# 2026-12-25: a plate (o0) and a spoon (o1) both carry a "place" card. The
# spoon's card is hidden from the robot; every look at it was chosen by the
# plate's card, found by its frame with the cutout's pictogram and a
# surround of 0.36-0.39 (limit 0.40), while the cutout's matches found
# nothing of the plate (2 matches on its box): 8 of 10 looks at the spoon
# sent to the plate. The looks at the plate's own card are sent.
name: a-card-alike-in-doubt-where-the-one-looked-at-is-hidden
description: "two place cards, the one looked at hidden from the robot"
seed: 9900029
catalog: ../../config/tasks.yml
objects: ../../scenes/objects.yml
pictogram_tasks: {}
user:
  scene: a-card-alike-in-doubt-where-the-one-looked-at-is-hidden.scene.yml
  head:
    eye:
    - -0.008309158442898396
    - 0.0747849528411656
    - 0.48223195200251706
    look_at:
    - 0.5860912096027668
    - 0.06448177115037179
    - 0.02
    sway_deg: 1.0
    sway_hz: 0.3
  camera: pupil-core-world-1280x720
robot:
  scene: a-card-alike-in-doubt-where-the-one-looked-at-is-hidden.scene.yml
  pictograms: true
  camera: d455-640x480
  arm:
    camera_look_at:
      eye:
      - 0.1347055769102053
      - 0.13855122311054935
      - 0.47357931937806047
      target:
      - 0.629019036579991
      - 0.11451664437056946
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
  looped: true
selections: 10
