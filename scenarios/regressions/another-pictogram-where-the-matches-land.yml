# From the random-scene tune range (random-scenes-tune, seed 3000012): the
# hand-over card on a blue mug (o0), the place card on a tea box (o1). The
# cutout's matches of a look at the mug verify on the tea box's card frame
# too (9-11 inliers, every card has the same frame) and place the card
# there, on a flat square or another pictogram: that must not refuse the
# mug, whose card is found by its frame.
name: another-pictogram-where-the-matches-land
description: "hand-over on a mug, place on a tea box whose frame the matches land on"
seed: 3000012
catalog: ../../config/tasks.yml
objects: ../../scenes/objects.yml
pictogram_tasks: {}
user:
  scene: another-pictogram-where-the-matches-land.scene.yml
  head:
    eye:
    - -0.04730575950122797
    - 0.2910319146667947
    - 0.4151139889636221
    look_at:
    - 0.6281015514831645
    - -0.09617039601344127
    - 0.02
    sway_deg: 1.0
    sway_hz: 0.3
  camera: pupil-core-world-1280x720
robot:
  scene: another-pictogram-where-the-matches-land.scene.yml
  pictograms: true
  camera: d455-640x480
  arm:
    camera_look_at:
      eye:
      - 0.06902489237567429
      - 0.07616515929225026
      - 0.4545447368011652
      target:
      - 0.5962208509225992
      - -0.061745138885271285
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
  looped: true
selections: 10
