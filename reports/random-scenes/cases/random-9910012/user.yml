table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:butterfly.jpg
      crop: null
  repeat:
  - 6.782179419581183
  - 9.796481383839488
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: stripes
      base:
      - 45
      - 160
      - 51
      accent:
      - 60
      - 113
      - 147
      text: null
      seed: 15507107207625327611
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: wood
      base:
      - 152
      - 123
      - 69
      accent:
      - 244
      - 147
      - 77
      text: null
      seed: 11569568465713956301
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
  ambient: 0.3877863121449341
  diffuse: 0.835578988863807
  direction:
  - 0.7972731286686743
  - 0.42847017725424164
  - -1.0
  gain: 1.2634136532339277
objects:
- id: o0
  type: tea-box
  at:
  - 0.8726166523979555
  - 0.3041834047733038
  yaw_deg: -20.58496717837633
  pictogram:
    task: hand-over
    size: 0.05142615086745059
    facing_deg: 147.32759960012547
    height: null
    tilt_deg: 17.829937347702135
- id: o1
  type: lamp
  at:
  - 0.4327707089642326
  - 0.4097781381427826
  yaw_deg: -24.352774055243763
  pictogram:
    task: switch-light
    size: 0.05571611803092137
    facing_deg: 203.3340295863474
    height: null
    tilt_deg: 8.987216211127027
- id: o2
  type: bottle-water
  at:
  - 0.5944982803101485
  - 0.005001212797033805
  yaw_deg: -21.506438978865702
  pictogram:
    task: pick
    size: 0.060025955105246026
    facing_deg: 150.61614195968485
    height: null
    tilt_deg: 11.49789408032869
- id: o3
  type: bottle-water
  at:
  - 0.3624294631313474
  - -0.05191072562096793
  yaw_deg: -2.7591056771396083
  pictogram: null
- id: o4
  type: mug-blue
  at:
  - 0.780001419547184
  - -0.4038732225695202
  yaw_deg: 2.547332939468774
  pictogram:
    task: pick
    size: 0.04745707011112302
    facing_deg: 189.52831480714184
    height: null
    tilt_deg: 5.839758821440322
- id: o5
  type: hairbrush
  at:
  - 0.33184904119652125
  - 0.132463816599064
  yaw_deg: -23.854342297254192
  pictogram:
    task: scratch
    size: 0.041722361350671554
    facing_deg: 170.70306115041208
    height: null
    tilt_deg: 13.358205516389038
