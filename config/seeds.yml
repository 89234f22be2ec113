# The project's one seed registry: which seeds make which scenes, and what
# the scenes made from them may be used for. Every generated data set,
# benchmark and evaluation takes its seeds from a range named here; the
# ranges never overlap (a test checks it).
#
#   train   fits model weights
#   val     picks a model's checkpoint and operating threshold
#   tune    fits a component's thresholds and design choices
#   report  the figures we publish: nothing is ever fitted to them
#
# Ranges are inclusive. Scenes from a `report` range also draw their
# surfaces from `report_photos`, photographs that no training or tuning
# scene shows: a user's table is never one of ours.
ranges:
  detector-train:         { first: 1000000, last: 1999999, use: train }
  detector-val:           { first: 2000000, last: 2099999, use: val }
  random-scenes-tune:     { first: 3000000, last: 3009999, use: tune }
  natural-viewing-tune:   { first: 4000000, last: 4009999, use: tune }
  detector-test:          { first: 9000000, last: 9099999, use: report }
  random-scenes-report:   { first: 9910000, last: 9919999, use: report }
  # The first random-scenes report ranges: their false sends were looked at
  # to find matcher faults (2026-12-18: two; then the card on an object its
  # task does not take), so they report nothing any more.
  random-scenes-seen:     { first: 9100000, last: 9109999, use: tune }
  random-scenes-seen-2:   { first: 9300000, last: 9309999, use: tune }
  # Reported from until 2026-12-18 (session 19), when one of its tables was
  # read to choose the matcher's next rule (the twin told apart by its look).
  random-scenes-seen-3:   { first: 9400000, last: 9409999, use: tune }
  # Reported from at 4cb2073 (reports/random-scenes, session 19); then its
  # other-table false send was looked at.
  random-scenes-seen-4:   { first: 9500000, last: 9509999, use: tune }
  # Reported from until 2026-12-23 (reports/random-scenes at fefbf7e); then
  # its false sends were looked at (9600016: a twin carrying another task's
  # card, scenarios/regressions/a-twin-with-another-tasks-card.yml).
  random-scenes-seen-5:   { first: 9600000, last: 9609999, use: tune }
  # Reported from until 2026-12-23 (reports/random-scenes at d3ce51b); then
  # its false sends were read: the wrong-object ones (9700023, 9700024)
  # and the localizer's (a lamp, a water bottle, a plate over 2 cm off).
  random-scenes-seen-6:   { first: 9700000, last: 9709999, use: tune }
  # Reported from until 2026-12-25 (reports/random-scenes at 575877e); then
  # its wrong matches were read (9800004: a card alike chosen while the
  # matches placed the card on the one looked at,
  # scenarios/regressions/a-card-alike-seen-too-poorly.yml).
  random-scenes-seen-7:   { first: 9800000, last: 9809999, use: tune }
  # Reported from at ac979d3 (reports/random-scenes, 2026-12-25: 22 false
  # sends); then its false sends were read (9900004, 9900029: a card alike
  # in doubt while the one looked at is hidden,
  # scenarios/regressions/a-card-alike-in-doubt-where-the-one-looked-at-is-hidden.yml).
  random-scenes-seen-8:   { first: 9900000, last: 9909999, use: tune }
  natural-viewing-report: { first: 9200000, last: 9209999, use: report }

# Real photographs for tables, walls and posters of generated scenes
# (`opencv:` Debian's opencv-doc; `skimage:` the scikit-image wheel's data).
fit_photos:
  - "opencv:graf1.png"
  - "opencv:building.jpg"
  - "opencv:fruits.jpg"
  - "opencv:baboon.jpg"
  - "opencv:board.jpg"
  - "opencv:home.jpg"
  - "opencv:leuvenA.jpg"
  - "opencv:aero1.jpg"
  - "skimage:brick.png"
  - "skimage:coffee.png"
report_photos:
  - "opencv:messi5.jpg"
  - "opencv:butterfly.jpg"
  - "opencv:HappyFish.jpg"
  - "opencv:blox.jpg"
  - "opencv:starry_night.jpg"
  - "skimage:grass.png"
  - "skimage:gravel.png"
  - "skimage:chelsea.png"
