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
  - 8.707358669504025
  - 12.57729585595026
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
      - 209
      - 245
      - 120
      accent:
      - 131
      - 154
      - 179
      text: null
      seed: 10457511262326637402
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:grass.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.5007207726362216
  diffuse: 0.4910996322594149
  direction:
  - -0.46648532370730716
  - -0.4374821261514729
  - -1.0
  gain: 0.5106390868363121
objects:
- id: o0
  type: bottle-juice
  at:
  - 0.8110585804762356
  - 0.41961928627343587
  yaw_deg: 13.622012259791347
  pictogram:
    task: pick
    size: 0.06830429915108034
    facing_deg: 153.07483349447833
    height: null
    tilt_deg: 13.016805524925573
- id: o1
  type: mug-white
  at:
  - 0.6861863616276428
  - 0.1996272393033036
  yaw_deg: -21.516679278194427
  pictogram:
    task: pick
    size: 0.05511720500018502
    facing_deg: 185.4679797560691
    height: null
    tilt_deg: 16.80890693243178
- id: o2
  type: hairbrush
  at:
  - 0.902335258186052
  - -0.27558242988656767
  yaw_deg: -14.51637913450587
  pictogram:
    task: brush
    size: 0.04523647375006842
    facing_deg: 147.16929029810035
    height: null
    tilt_deg: 7.8852399711035215
