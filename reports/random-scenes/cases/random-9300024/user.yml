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
      - 233
      - 181
      - 221
      accent:
      - 63
      - 98
      - 170
      text: null
      seed: 12717712678424935728
  repeat:
  - 6.983477234982113
  - 10.087244894974162
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:starry_night.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 205
      - 111
      - 41
      accent:
      - 56
      - 144
      - 199
      text: null
      seed: 8120196575465219647
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:gravel.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.46353094433381725
  diffuse: 0.6140630785171732
  direction:
  - -0.14449122562813987
  - -0.2743830143024141
  - -1.0
  gain: 1.4490025280735583
objects:
- id: o0
  type: lamp
  at:
  - 0.5599726238429272
  - -0.4173474836494956
  yaw_deg: 21.448948978546646
  pictogram:
    task: scratch
    size: 0.058161509612199715
    facing_deg: 201.03133325332772
    height: null
    tilt_deg: 0.6390186684710875
- id: o1
  type: spoon
  at:
  - 0.5276497768621299
  - -0.0816849571440554
  yaw_deg: 15.977523641350686
  pictogram: null
- id: o2
  type: plate
  at:
  - 0.5310753573361149
  - 0.18583039803491294
  yaw_deg: 16.595170649260552
  pictogram:
    task: scratch
    size: 0.05540929255567496
    facing_deg: 147.72336822022365
    height: null
    tilt_deg: 12.639575837849012
