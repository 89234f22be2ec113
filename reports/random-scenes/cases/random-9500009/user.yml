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
  - 2.498781195991471
  - 3.609350616432125
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:butterfly.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 167
      - 199
      - 31
      accent:
      - 222
      - 218
      - 114
      text: null
      seed: 16145483961384502178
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
  ambient: 0.575618504933507
  diffuse: 0.7013524607135471
  direction:
  - 0.6812609506410685
  - -0.41966527561218503
  - -1.0
  gain: 0.6486263417993381
objects:
- id: o0
  type: mug-blue
  at:
  - 0.47680427188113694
  - -0.04721620546732633
  yaw_deg: 11.08573219150881
  pictogram:
    task: hand-over
    size: 0.06155198689027361
    facing_deg: 149.32635008084213
    height: null
    tilt_deg: 9.606790282451207
- id: o1
  type: book
  at:
  - 0.7574196779122416
  - 0.1739421903528201
  yaw_deg: -18.13686304342991
  pictogram:
    task: hand-over
    size: 0.0662835417630798
    facing_deg: 167.12581913808737
    height: null
    tilt_deg: 6.576929360623853
- id: o2
  type: apple
  at:
  - 0.866045393282718
  - 0.2960748712837245
  yaw_deg: 29.64242889262507
  pictogram: null
- id: o3
  type: hairbrush
  at:
  - 0.5327907007297472
  - 0.20250425445818437
  yaw_deg: 9.067519865631816
  pictogram:
    task: pick
    size: 0.06698413637622237
    facing_deg: 168.37669713015646
    height: null
    tilt_deg: 16.216343638637444
