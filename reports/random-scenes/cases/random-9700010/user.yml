table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:chelsea.png
      crop: null
  repeat:
  - 9.608577464292798
  - 13.87905633731182
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 107
      - 234
      - 73
      accent:
      - 113
      - 211
      - 89
      text: null
      seed: 8557329653544483413
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 48
      - 108
      - 138
      accent:
      - 54
      - 238
      - 73
      text: null
      seed: 11529750002677461930
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:HappyFish.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.3130079581762781
  diffuse: 0.48022430967715085
  direction:
  - 0.06251808995536834
  - -0.6965413969191232
  - -1.0
  gain: 0.7931079420037829
objects:
- id: o0
  type: spoon
  at:
  - 0.6361664699519792
  - -0.09544797865901766
  yaw_deg: -7.850444512352087
  pictogram:
    task: pick
    size: 0.05998109933549855
    facing_deg: 151.39300103688194
    height: null
    tilt_deg: 14.68638961447606
- id: o1
  type: mug-white
  at:
  - 0.6163601322111764
  - 0.18176589982166763
  yaw_deg: -25.065236741896104
  pictogram:
    task: drink
    size: 0.06405207782454787
    facing_deg: 207.36142993521298
    height: null
    tilt_deg: 1.1629512335379477
- id: o2
  type: fork
  at:
  - 0.44423296781656807
  - -0.3006408003005565
  yaw_deg: 17.743043060106544
  pictogram: null
