table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: speckle
      base:
      - 177
      - 99
      - 130
      accent:
      - 147
      - 232
      - 77
      text: null
      seed: 9257496307406352447
  repeat:
  - 6.347526118684659
  - 9.168648838100063
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: skimage:gravel.png
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 161
      - 79
      - 204
      accent:
      - 38
      - 140
      - 235
      text: null
      seed: 6655827221008793
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:messi5.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.4882653852565125
  diffuse: 0.5033967241080988
  direction:
  - 0.5616894088647872
  - 0.18692604283382475
  - -1.0
  gain: 1.1122156170418822
objects:
- id: o0
  type: hairbrush
  at:
  - 0.4120271288454527
  - -0.17221046234484902
  yaw_deg: 5.996154580268168
  pictogram:
    task: place
    size: 0.06260803957034594
    facing_deg: 174.62550954239106
    height: null
    tilt_deg: 3.858357316096246
- id: o1
  type: fork
  at:
  - 0.7484155327574251
  - -0.37821241613839374
  yaw_deg: -8.796577654585555
  pictogram:
    task: pick
    size: 0.044822200613270316
    facing_deg: 213.36193633189419
    height: null
    tilt_deg: 6.773897598239764
- id: o2
  type: mug-blue
  at:
  - 0.7211839498586423
  - 0.3565448528861689
  yaw_deg: 15.765623684072615
  pictogram: null
- id: o3
  type: cup-red
  at:
  - 0.4949757358096467
  - 0.03673753630320675
  yaw_deg: -15.571350902649801
  pictogram: null
- id: o4
  type: mug-blue
  at:
  - 0.6550097094507173
  - -0.1153873121029268
  yaw_deg: -19.83093247318516
  pictogram:
    task: drink
    size: 0.06754012718625857
    facing_deg: 183.67728939203755
    height: null
    tilt_deg: 16.171317912236706
- id: o5
  type: bottle-water
  at:
  - 0.8022417851814925
  - 0.15339934042775483
  yaw_deg: 15.154564260812833
  pictogram:
    task: hand-over
    size: 0.06531104080639566
    facing_deg: 158.00296746960825
    height: null
    tilt_deg: 0.6771067334193726
