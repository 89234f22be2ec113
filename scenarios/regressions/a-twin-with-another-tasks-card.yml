# From the random-scene report range as it was until 2026-12-23 (seed 9600016,
# now random-scenes-seen-5): two tea boxes alike, the pick card on o0, the
# place card on o1 (and pick on a red cup, o2). A look at o0's card whose
# frame the cutout did not show was matched on the twin o1 and sent there:
# the matches placed the card on o1's place card.
name: a-twin-with-another-tasks-card
description: "two tea boxes alike, pick on one, place on the other"
seed: 9600016
catalog: ../../config/tasks.yml
objects: ../../scenes/objects.yml
pictogram_tasks: {}
user:
  scene: a-twin-with-another-tasks-card.scene.yml
  head:
    eye:
    - -0.00787020758858853
    - -0.33203957646768534
    - 0.5174233806480102
    look_at:
    - 0.6822479963053814
    - -0.11208636675977696
    - 0.02
    sway_deg: 1.0
    sway_hz: 0.3
  camera: pupil-core-world-1280x720
robot:
  scene: a-twin-with-another-tasks-card.scene.yml
  pictograms: true
  camera: d455-640x480
  arm:
    camera_look_at:
      eye:
      - 0.08208983132955072
      - -0.010022574893349845
      - 0.5235322290833446
      target:
      - 0.6305010045246761
      - -0.05454132872917089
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
selections: 20
