table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:grass.png
      crop: null
  repeat:
  - 4.248223450859031
  - 6.136322762351933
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
      kind: speckle
      base:
      - 35
      - 171
      - 174
      accent:
      - 109
      - 168
      - 54
      text: null
      seed: 7492879540809883174
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:blox.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.5753251492513435
  diffuse: 0.755363453166282
  direction:
  - 0.00418887916579469
  - 0.4658200159639623
  - -1.0
  gain: 0.46561842905464307
objects:
- id: o0
  type: bottle-juice
  at:
  - 0.49301896262255474
  - -0.4366622358313961
  yaw_deg: 2.645004547549121
  pictogram:
    task: pick
    size: 0.051651747232907566
    facing_deg: 203.93275062053894
    height: null
    tilt_deg: 13.381756358286228
- id: o1
  type: book
  at:
  - 0.8177835594761556
  - -0.04456286110046159
  yaw_deg: 6.127554978891652
  pictogram:
    task: pick
    size: 0.046429845364288805
    facing_deg: 198.70357940746402
    height: null
    tilt_deg: 14.7489511048797
- id: o2
  type: book
  at:
  - 0.4731098644861327
  - 0.2228874155775917
  yaw_deg: -3.7336162845597656
  pictogram:
    task: place
    size: 0.05758273329046231
    facing_deg: 193.79268371731126
    height: null
    tilt_deg: 9.450705029746134
- id: o3
  type: bottle-juice
  at:
  - 0.3916299844415776
  - -0.145507272504502
  yaw_deg: 5.629403492978241
  pictogram:
    task: hand-over
    size: 0.06516210726152337
    facing_deg: 186.46547958953644
    height: null
    tilt_deg: 8.103904459811861
- id: o4
  type: tea-box
  at:
  - 0.8787596873228931
  - 0.14958072400259656
  yaw_deg: 5.325945940500162
  pictogram:
    task: hand-over
    size: 0.057669335874496144
    facing_deg: 158.8848902724962
    height: null
    tilt_deg: 8.713136816139624
- id: o5
  type: spoon
  at:
  - 0.5700638989275829
  - -0.25593102288771385
  yaw_deg: 25.047600391862233
  pictogram:
    task: eat
    size: 0.060355812091432745
    facing_deg: 179.3714033215483
    height: null
    tilt_deg: 13.42061400056496
