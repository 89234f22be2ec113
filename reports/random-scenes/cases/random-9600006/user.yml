table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:messi5.jpg
      crop: null
  repeat:
  - 3.587901893374836
  - 5.182524957096986
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:HappyFish.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 184
      - 225
      - 127
      accent:
      - 159
      - 194
      - 193
      text: null
      seed: 7669045733204604295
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
  ambient: 0.6233391644577998
  diffuse: 0.4539818868814723
  direction:
  - 0.3576195931471524
  - 0.23300738691063794
  - -1.0
  gain: 0.8896532739059234
objects:
- id: o0
  type: fork
  at:
  - 0.8281033082260083
  - -0.13078648066782958
  yaw_deg: 14.380179282737565
  pictogram: null
- id: o1
  type: tea-box
  at:
  - 0.9131489215624992
  - 0.016196815674946307
  yaw_deg: 6.655116471378605
  pictogram:
    task: place
    size: 0.05922157700972684
    facing_deg: 192.54690929809175
    height: null
    tilt_deg: 2.4585225243941933
- id: o2
  type: fork
  at:
  - 0.3418148766672645
  - -0.3989848066598623
  yaw_deg: 25.182671215599832
  pictogram: null
- id: o3
  type: cup-red
  at:
  - 0.6429372736514037
  - -0.048348793179556364
  yaw_deg: 5.0775261509090654
  pictogram: null
- id: o4
  type: tea-box
  at:
  - 0.524964725354539
  - 0.08818819191409927
  yaw_deg: -21.436228474132477
  pictogram:
    task: place
    size: 0.06414955038539762
    facing_deg: 201.1739725349998
    height: null
    tilt_deg: 8.37379523061796
- id: o5
  type: fork
  at:
  - 0.3981230379163325
  - 0.3917634996517343
  yaw_deg: 21.28659049836
  pictogram:
    task: place
    size: 0.06277801969617344
    facing_deg: 147.2234007758646
    height: null
    tilt_deg: 1.0031974075942873
- id: o6
  type: cup-red
  at:
  - 0.7335470572821212
  - 0.3794855338645453
  yaw_deg: 1.3775223203124582
  pictogram:
    task: place
    size: 0.05390939981194459
    facing_deg: 203.47157014146308
    height: null
    tilt_deg: 13.00012121100869
- id: o7
  type: bottle-water
  at:
  - 0.5844301467033975
  - -0.3054384111223047
  yaw_deg: -18.883955378918195
  pictogram:
    task: pick
    size: 0.06241919552716793
    facing_deg: 213.4605491378652
    height: null
    tilt_deg: 9.757696357993503
