table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:HappyFish.jpg
      crop: null
  repeat:
  - 6.333224055911879
  - 9.147990302983827
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 240
      - 142
      - 43
      accent:
      - 157
      - 189
      - 67
      text: null
      seed: 1292966025561988442
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 227
      - 33
      - 74
      accent:
      - 212
      - 94
      - 67
      text: null
      seed: 7552874711374263590
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:starry_night.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.3617838157396831
  diffuse: 0.738187937221226
  direction:
  - 0.11964085077254472
  - -0.6986378540740262
  - -1.0
  gain: 0.9960301297235775
objects:
- id: o0
  type: bottle-juice
  at:
  - 0.6659581040652457
  - 0.17556184089325752
  yaw_deg: 12.135444348473897
  pictogram:
    task: hand-over
    size: 0.059010950171419885
    facing_deg: 145.60611620739405
    height: null
    tilt_deg: 0.5463907265519463
- id: o1
  type: spoon
  at:
  - 0.5828439274625704
  - -0.016242060982872532
  yaw_deg: 10.98003860721063
  pictogram: null
- id: o2
  type: bottle-water
  at:
  - 0.44254580681468636
  - 0.1332908211328169
  yaw_deg: -5.225218361329702
  pictogram:
    task: hand-over
    size: 0.05545181526988119
    facing_deg: 178.28601246796268
    height: null
    tilt_deg: 16.00061097091737
- id: o3
  type: spoon
  at:
  - 0.3337389341924053
  - -0.040324302887639885
  yaw_deg: -13.11165628498216
  pictogram:
    task: pick
    size: 0.05936746040149869
    facing_deg: 195.03785609629097
    height: null
    tilt_deg: 11.89639760142095
- id: o4
  type: bottle-water
  at:
  - 0.586806450224629
  - 0.3747242687626754
  yaw_deg: -13.608683523247144
  pictogram: null
- id: o5
  type: hairbrush
  at:
  - 0.6076402066802178
  - -0.3809823940124226
  yaw_deg: 1.189323745153974
  pictogram:
    task: brush
    size: 0.04363516757801873
    facing_deg: 169.7178763760818
    height: null
    tilt_deg: 15.452055413423853
- id: o6
  type: hairbrush
  at:
  - 0.7833497881339774
  - 0.4538691623437705
  yaw_deg: -20.388323928933644
  pictogram: null
