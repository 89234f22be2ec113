table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: checks
      base:
      - 240
      - 126
      - 217
      accent:
      - 208
      - 105
      - 42
      text: null
      seed: 12615092034598304927
  repeat:
  - 3.781250417677617
  - 5.461806158867669
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:blox.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 194
      - 214
      - 66
      accent:
      - 165
      - 235
      - 113
      text: null
      seed: 17430609617370401335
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
  ambient: 0.3290033163615819
  diffuse: 0.47778202872923375
  direction:
  - 0.4503564500488757
  - 0.07061493032744615
  - -1.0
  gain: 0.975773421439631
objects:
- id: o0
  type: mug-blue
  at:
  - 0.5408215285829692
  - -0.34438738668203517
  yaw_deg: -28.58695382656919
  pictogram:
    task: hand-over
    size: 0.044645956405271615
    facing_deg: 207.5459397489089
    height: null
    tilt_deg: 16.930696971050274
- id: o1
  type: spoon
  at:
  - 0.3353796900882208
  - -0.1343990194848908
  yaw_deg: -13.53225942524185
  pictogram:
    task: hand-over
    size: 0.058392849681975986
    facing_deg: 174.39532871026583
    height: null
    tilt_deg: 19.52843853500324
- id: o2
  type: cup-red
  at:
  - 0.8349466880841555
  - -0.2909857930701583
  yaw_deg: 24.668981025523415
  pictogram:
    task: brush
    size: 0.06190250891119629
    facing_deg: 196.76146492410436
    height: null
    tilt_deg: 7.734840691333669
- id: o3
  type: bottle-water
  at:
  - 0.45977317129819656
  - 0.4063360105119447
  yaw_deg: -6.564359732998998
  pictogram:
    task: hand-over
    size: 0.041344623415934575
    facing_deg: 213.32131209829365
    height: null
    tilt_deg: 14.461084404388668
- id: o4
  type: mug-blue
  at:
  - 0.42060369076290005
  - 0.11344385314079526
  yaw_deg: 12.063450689708965
  pictogram:
    task: place
    size: 0.05534028737676673
    facing_deg: 146.90490160481448
    height: null
    tilt_deg: 8.155703427983507
- id: o5
  type: apple
  at:
  - 0.8783148742269657
  - 0.0904655566789283
  yaw_deg: 24.038817289266746
  pictogram:
    task: scratch
    size: 0.06844574885042762
    facing_deg: 199.8149067855876
    height: null
    tilt_deg: 4.5262787035456675
- id: o6
  type: mug-white
  at:
  - 0.6891811193129326
  - 0.0449323478650034
  yaw_deg: 29.19767799009007
  pictogram:
    task: fill-cup
    size: 0.04317325806925768
    facing_deg: 188.93473768334886
    height: null
    tilt_deg: 10.300623696816666
