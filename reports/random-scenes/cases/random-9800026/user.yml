table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:gravel.png
      crop: null
  repeat:
  - 8.10420987682898
  - 11.706080933197416
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:starry_night.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: speckle
      base:
      - 114
      - 235
      - 123
      accent:
      - 114
      - 183
      - 88
      text: null
      seed: 406987362579752674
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
  ambient: 0.38439359287805935
  diffuse: 0.6990388509108799
  direction:
  - -0.5807323403084234
  - 0.7037321460991461
  - -1.0
  gain: 0.780932014010955
objects:
- id: o0
  type: cup-red
  at:
  - 0.6379668261170288
  - -0.272620405503468
  yaw_deg: -17.88539745947402
  pictogram:
    task: pick
    size: 0.05501393903391353
    facing_deg: 171.46884906671215
    height: null
    tilt_deg: 16.09469469894306
- id: o1
  type: book
  at:
  - 0.7933960828391142
  - -0.17236593110492746
  yaw_deg: -29.924775175311176
  pictogram: null
- id: o2
  type: mug-blue
  at:
  - 0.5003546415034507
  - 0.16258161258498074
  yaw_deg: -9.589117247426742
  pictogram:
    task: hand-over
    size: 0.05140931396389717
    facing_deg: 193.22317280668776
    height: null
    tilt_deg: 17.851270343856974
