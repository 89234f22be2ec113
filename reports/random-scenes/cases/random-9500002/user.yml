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
      - 166
      - 240
      - 112
      accent:
      - 150
      - 208
      - 55
      text: null
      seed: 13037916123104048517
  repeat:
  - 9.524637234203212
  - 13.757809338293528
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: stripes
      base:
      - 216
      - 45
      - 104
      accent:
      - 72
      - 249
      - 206
      text: null
      seed: 11528718642906104987
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: speckle
      base:
      - 102
      - 74
      - 150
      accent:
      - 173
      - 107
      - 205
      text: null
      seed: 2429158129686235520
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:HappyFish.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.655944878044301
  diffuse: 0.5768790966216445
  direction:
  - 0.3352606684438073
  - 0.25084970553824126
  - -1.0
  gain: 1.0498186655919703
objects:
- id: o0
  type: hairbrush
  at:
  - 0.8138984382410737
  - -0.002418571093835276
  yaw_deg: 14.652436118035787
  pictogram:
    task: place
    size: 0.06585762143423302
    facing_deg: 169.19153918662795
    height: null
    tilt_deg: 5.045975315638218
- id: o1
  type: mug-white
  at:
  - 0.7381022811298592
  - -0.3302625503193832
  yaw_deg: 15.956001810881311
  pictogram:
    task: place
    size: 0.04470947758498367
    facing_deg: 208.59915458540303
    height: null
    tilt_deg: 3.1762224578934273
- id: o2
  type: spoon
  at:
  - 0.6020936058635336
  - -0.144524491119286
  yaw_deg: 5.89149964243866
  pictogram:
    task: place
    size: 0.052197085481672525
    facing_deg: 145.7037206688905
    height: null
    tilt_deg: 11.92260254782402
- id: o3
  type: spoon
  at:
  - 0.6146268360220056
  - 0.2270860252969966
  yaw_deg: 26.44442627710226
  pictogram:
    task: place
    size: 0.05325100805235817
    facing_deg: 192.72657506368216
    height: null
    tilt_deg: 12.523491045109022
- id: o4
  type: cup-red
  at:
  - 0.44223751114206644
  - 0.2714595082496568
  yaw_deg: 8.542628765692157
  pictogram:
    task: hand-over
    size: 0.052617716866487474
    facing_deg: 175.5191329221845
    height: null
    tilt_deg: 6.856406243985833
- id: o5
  type: cup-red
  at:
  - 0.4086391892998801
  - -0.05663108880794128
  yaw_deg: 7.154082784925606
  pictogram:
    task: pick
    size: 0.051358207973231165
    facing_deg: 214.3824144180042
    height: null
    tilt_deg: 7.184215959231195
