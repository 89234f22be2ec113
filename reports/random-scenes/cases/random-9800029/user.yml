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
      - 124
      - 134
      - 238
      accent:
      - 206
      - 176
      - 79
      text: null
      seed: 7198491928291823171
  repeat:
  - 5.883404409006179
  - 8.498250813008925
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: stripes
      base:
      - 27
      - 39
      - 177
      accent:
      - 76
      - 206
      - 125
      text: null
      seed: 16343949276600217089
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: stripes
      base:
      - 25
      - 202
      - 210
      accent:
      - 240
      - 38
      - 147
      text: null
      seed: 4444290884785809085
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: skimage:grass.png
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.36744880901228893
  diffuse: 0.5851808180595142
  direction:
  - 0.03020249671755726
  - 0.12181943920068539
  - -1.0
  gain: 1.5159627108651121
objects:
- id: o0
  type: lamp
  at:
  - 0.5116476019554942
  - -0.20157395438487585
  yaw_deg: -9.112500645937757
  pictogram:
    task: switch-light
    size: 0.04411114410861113
    facing_deg: 179.51252985476953
    height: null
    tilt_deg: 19.821233761403448
- id: o1
  type: tea-box
  at:
  - 0.4121680853169472
  - 0.20259055808083756
  yaw_deg: 5.719898071695944
  pictogram:
    task: place
    size: 0.055470064677820105
    facing_deg: 167.1442951480305
    height: null
    tilt_deg: 4.9817034694713325
- id: o2
  type: cup-red
  at:
  - 0.5854927621066474
  - 0.1638760974229946
  yaw_deg: -4.488777950114088
  pictogram:
    task: pick
    size: 0.0638458740896593
    facing_deg: 174.204540790201
    height: null
    tilt_deg: 11.00910359533238
- id: o3
  type: apple
  at:
  - 0.5879625176823403
  - -0.058544066661472716
  yaw_deg: 9.03901764491954
  pictogram: null
- id: o4
  type: bottle-water
  at:
  - 0.8350205763169088
  - -0.26077879359804107
  yaw_deg: -20.646824887919042
  pictogram:
    task: place
    size: 0.06236060149076862
    facing_deg: 198.83634829780118
    height: null
    tilt_deg: 16.113697832472326
- id: o5
  type: cup-red
  at:
  - 0.912334422503956
  - -0.02538342714265758
  yaw_deg: -2.689593928420649
  pictogram:
    task: drink
    size: 0.06790929834750321
    facing_deg: 195.82376173725248
    height: null
    tilt_deg: 10.779733451419444
