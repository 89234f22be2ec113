table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: stripes
      base:
      - 53
      - 78
      - 49
      accent:
      - 127
      - 239
      - 147
      text: null
      seed: 8127478509136910152
  repeat:
  - 7.965808143837336
  - 11.506167318876152
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: stripes
      base:
      - 63
      - 142
      - 51
      accent:
      - 46
      - 84
      - 218
      text: null
      seed: 14234656241718786695
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 147
      - 205
      - 241
      accent:
      - 127
      - 79
      - 218
      text: null
      seed: 4448133575235602583
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: skimage:chelsea.png
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.5384229855505837
  diffuse: 0.4012571902241584
  direction:
  - 0.1759910692027471
  - 0.269233218318768
  - -1.0
  gain: 0.762118996874729
objects:
- id: o0
  type: apple
  at:
  - 0.6700596602635579
  - 0.15057344499096983
  yaw_deg: 0.20832320457829212
  pictogram: null
- id: o1
  type: apple
  at:
  - 0.5945691678543155
  - 0.36158256600659033
  yaw_deg: -1.7248516156688751
  pictogram: null
- id: o2
  type: bottle-juice
  at:
  - 0.5687285277825248
  - -0.43036732146436424
  yaw_deg: 19.05237955000186
  pictogram:
    task: pick
    size: 0.05
    facing_deg: 180.0
    height: null
    tilt_deg: 0.0
- id: o3
  type: lamp
  at:
  - 0.8727291635138235
  - 0.39317327488358456
  yaw_deg: 27.144014861677668
  pictogram: null
- id: o4
  type: mug-blue
  at:
  - 0.3413262635179599
  - 0.387502993375003
  yaw_deg: 19.39989636948677
  pictogram: null
