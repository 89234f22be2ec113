table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: wood
      base:
      - 101
      - 204
      - 131
      accent:
      - 42
      - 232
      - 73
      text: null
      seed: 7135624382436915358
  repeat:
  - 3.0204857552764857
  - 4.362923868732701
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:blox.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 154
      - 46
      - 207
      accent:
      - 60
      - 132
      - 177
      text: null
      seed: 1426106934073482619
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:butterfly.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.5549831596043683
  diffuse: 0.6312172420593849
  direction:
  - -0.5271540364821827
  - 0.5548428023170568
  - -1.0
  gain: 1.0974879741274925
objects:
- id: o0
  type: spoon
  at:
  - 0.3452144100453614
  - -0.15010621502989224
  yaw_deg: 28.5653319531625
  pictogram:
    task: eat
    size: 0.05086597020915486
    facing_deg: 159.94438285691825
    height: null
    tilt_deg: 16.23270803255268
- id: o1
  type: apple
  at:
  - 0.6164198717706698
  - 0.2827746079093732
  yaw_deg: -24.067112512253054
  pictogram: null
- id: o2
  type: mug-white
  at:
  - 0.617910537061434
  - -0.23649479598808001
  yaw_deg: 20.63841199621737
  pictogram:
    task: place
    size: 0.04131860038932037
    facing_deg: 183.1954463024042
    height: null
    tilt_deg: 4.619325944233443
- id: o3
  type: hairbrush
  at:
  - 0.7547597688022902
  - -0.35020129206535944
  yaw_deg: 4.205716724986807
  pictogram:
    task: scratch
    size: 0.043986652102196905
    facing_deg: 202.46454483429255
    height: null
    tilt_deg: 7.041633991639213
- id: o4
  type: bottle-water
  at:
  - 0.7140321508891545
  - 0.13364256241918912
  yaw_deg: 24.471746592707497
  pictogram: null
