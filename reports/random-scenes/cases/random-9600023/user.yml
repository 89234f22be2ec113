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
      - 171
      - 177
      - 153
      accent:
      - 75
      - 55
      - 239
      text: null
      seed: 15139442043939993720
  repeat:
  - 9.681190351648569
  - 13.983941619047933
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
      kind: speckle
      base:
      - 52
      - 69
      - 80
      accent:
      - 75
      - 71
      - 59
      text: null
      seed: 1583990575746845602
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
  ambient: 0.5649083161577165
  diffuse: 0.548872726976848
  direction:
  - 0.6026028297860404
  - -0.49385650432263833
  - -1.0
  gain: 1.0885237206843863
objects:
- id: o0
  type: bottle-water
  at:
  - 0.4823169998407833
  - 0.3125220169295963
  yaw_deg: -10.18402904280292
  pictogram:
    task: place
    size: 0.06525340912173218
    facing_deg: 152.26841333212357
    height: null
    tilt_deg: 8.463394169913588
- id: o1
  type: bottle-water
  at:
  - 0.7199795126829399
  - -0.23589308740210752
  yaw_deg: -16.09879168466169
  pictogram:
    task: place
    size: 0.045487728935607256
    facing_deg: 169.87476195899887
    height: null
    tilt_deg: 0.5020804981355642
- id: o2
  type: bottle-juice
  at:
  - 0.6030031050116076
  - -0.013028468905311553
  yaw_deg: 11.06413155871386
  pictogram:
    task: place
    size: 0.06250990713803367
    facing_deg: 173.10656133202158
    height: null
    tilt_deg: 1.1710752387148293
- id: o3
  type: spoon
  at:
  - 0.40226106569753217
  - 0.08475430065046421
  yaw_deg: 2.3596471676231445
  pictogram:
    task: pick
    size: 0.04246189764742599
    facing_deg: 145.47623593380212
    height: null
    tilt_deg: 19.25328195636086
