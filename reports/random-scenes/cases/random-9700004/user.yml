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
      - 205
      - 189
      - 98
      accent:
      - 201
      - 105
      - 114
      text: null
      seed: 6975725858040524441
  repeat:
  - 6.853756453569185
  - 9.899870432933268
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: speckle
      base:
      - 191
      - 193
      - 33
      accent:
      - 22
      - 53
      - 63
      text: null
      seed: 5257390038052091404
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 231
      - 96
      - 78
      accent:
      - 99
      - 79
      - 197
      text: null
      seed: 16846690093798424010
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:blox.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.3354410891777101
  diffuse: 0.2904759934701102
  direction:
  - 0.24747786430784902
  - -0.24713630731421254
  - -1.0
  gain: 1.025492496061277
objects:
- id: o0
  type: apple
  at:
  - 0.42307496106315146
  - 0.3628710940887164
  yaw_deg: -17.545240978908087
  pictogram: null
- id: o1
  type: bottle-water
  at:
  - 0.688055022007857
  - -0.0748713201559109
  yaw_deg: 29.730780527552476
  pictogram:
    task: hand-over
    size: 0.055272705312726864
    facing_deg: 212.3595779280849
    height: null
    tilt_deg: 4.915761422152802
- id: o2
  type: mug-white
  at:
  - 0.4917130443455046
  - 0.14949033720057053
  yaw_deg: 12.533470926682128
  pictogram:
    task: hand-over
    size: 0.06855377689426559
    facing_deg: 210.26129572526236
    height: null
    tilt_deg: 11.677369466339478
- id: o3
  type: book
  at:
  - 0.46198188062604967
  - -0.03657955211974562
  yaw_deg: 1.888830855585045
  pictogram:
    task: pick
    size: 0.057045628352625284
    facing_deg: 206.97233236951257
    height: null
    tilt_deg: 13.35540026890258
- id: o4
  type: bottle-juice
  at:
  - 0.7352741792731285
  - -0.2418759554062039
  yaw_deg: -8.230143003670996
  pictogram: null
