# The table of seed 9300010 (scene::random_case), as generated.
table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: checks
      base:
      - 168
      - 214
      - 68
      accent:
      - 131
      - 232
      - 104
      text: null
      seed: 5296949896257967266
  repeat:
  - 5.318643400038667
  - 7.682484911166964
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 147
      - 134
      - 207
      accent:
      - 77
      - 239
      - 190
      text: null
      seed: 13261076662074646721
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 60
      - 118
      - 25
      accent:
      - 233
      - 50
      - 177
      text: null
      seed: 13162043630087899495
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:starry_night.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.43504376098498465
  diffuse: 0.44597369014114
  direction:
  - -0.31530179717281404
  - -0.21403480719055146
  - -1.0
  gain: 0.8519626657052964
objects:
- id: o0
  type: book
  at:
  - 0.5134845660063514
  - 0.011290830595006175
  yaw_deg: 25.90041016826651
  pictogram:
    task: hand-over
    size: 0.044709351918456555
    facing_deg: 170.33782303896015
    height: null
    tilt_deg: 0.25735808306772245
- id: o1
  type: fork
  at:
  - 0.6245523816255865
  - -0.19166832485241755
  yaw_deg: 17.04788131879952
  pictogram:
    task: hand-over
    size: 0.06119991548108235
    facing_deg: 147.00876683799487
    height: null
    tilt_deg: 12.787056227283013
- id: o2
  type: bottle-juice
  at:
  - 0.4547849261255542
  - -0.36477585814272684
  yaw_deg: -15.287028980172689
  pictogram:
    task: place
    size: 0.05144529987247041
    facing_deg: 202.0049126221011
    height: null
    tilt_deg: 3.9488615060983356
- id: o3
  type: bottle-water
  at:
  - 0.8395841156263444
  - 0.4390304802227316
  yaw_deg: 29.77276076223827
  pictogram:
    task: place
    size: 0.06155696648521825
    facing_deg: 164.71586821012096
    height: null
    tilt_deg: 17.50058914922361
- id: o4
  type: apple
  at:
  - 0.8148583398938662
  - 0.008682341704824825
  yaw_deg: 15.346418244106324
  pictogram:
    task: drink
    size: 0.06239313047944992
    facing_deg: 194.81298584501383
    height: null
    tilt_deg: 17.179784773655587
- id: o5
  type: plate
  at:
  - 0.36160552323186085
  - -0.0801471524813182
  yaw_deg: -19.474032934877492
  pictogram:
    task: drink
    size: 0.058929563897563125
    facing_deg: 170.8468259678855
    height: null
    tilt_deg: 4.346279493381
- id: o6
  type: tea-box
  at:
  - 0.6847933429160495
  - 0.26024816983364796
  yaw_deg: 26.923903003968228
  pictogram:
    task: eat
    size: 0.06421474435228479
    facing_deg: 158.92172815660012
    height: null
    tilt_deg: 1.7679913313282292
