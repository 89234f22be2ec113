table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:blox.jpg
      crop: null
  repeat:
  - 5.605392096389602
  - 8.096677472562758
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:messi5.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 47
      - 146
      - 20
      accent:
      - 35
      - 183
      - 49
      text: null
      seed: 2594393108077046221
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:butterfly.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.44883754396236614
  diffuse: 0.6234280392195917
  direction:
  - -0.30101073863881994
  - -0.47332887607662144
  - -1.0
  gain: 0.703228435881883
objects:
- id: o0
  type: fork
  at:
  - 0.5956618395523254
  - 0.15069763365915084
  yaw_deg: -18.321392772221216
  pictogram: null
- id: o1
  type: spoon
  at:
  - 0.339263108669621
  - -0.33505258583670416
  yaw_deg: -22.639076272886264
  pictogram:
    task: place
    size: 0.04299370704113395
    facing_deg: 147.1741475559831
    height: null
    tilt_deg: 6.629643201830695
- id: o2
  type: spoon
  at:
  - 0.6586721500913112
  - 0.3541092735313635
  yaw_deg: 5.2465095906906924
  pictogram:
    task: place
    size: 0.06554342533685598
    facing_deg: 208.31801809719497
    height: null
    tilt_deg: 8.04874738513664
