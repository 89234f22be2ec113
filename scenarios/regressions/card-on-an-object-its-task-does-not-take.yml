# A false send found by the random-scene benchmark (seed 9300010, since
# retired from reporting): the book (o0) and the fork (o1) both carry the
# hand-over card, which takes books but not forks. Looks at the book's card
# were refused by comparative matching, then sent in the wild to the fork,
# by the fork's card alone. Kept as a regression case for the matcher.
name: card-on-an-object-its-task-does-not-take
description: "the same card on a book and on a fork; hand-over takes books only"
seed: 9300010
catalog: ../../config/tasks.yml
objects: ../../scenes/objects.yml
pictogram_tasks: {}
user:
  scene: card-on-an-object-its-task-does-not-take.scene.yml
  head:
    eye:
    - -0.030966905541586574
    - -0.09854640943474541
    - 0.4003271287999353
    look_at:
    - 0.5702909145278265
    - 0.03083996802939251
    - 0.02
    sway_deg: 1.0
    sway_hz: 0.3
  camera: pupil-core-world-1280x720
robot:
  scene: card-on-an-object-its-task-does-not-take.scene.yml
  pictograms: true
  camera: d455-640x480
  arm:
    camera_look_at:
      eye:
      - 0.12532565700212106
      - -0.024174492002516146
      - 0.35012024948701725
      target:
      - 0.5535473248464362
      - 0.02055457099990804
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
  looped: true
selections: 20
