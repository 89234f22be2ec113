table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: stripes
      base:
      - 225
      - 103
      - 70
      accent:
      - 113
      - 76
      - 65
      text: null
      seed: 2971975125530596177
  repeat:
  - 5.578288229462723
  - 8.057527442557268
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 131
      - 47
      - 228
      accent:
      - 149
      - 42
      - 32
      text: null
      seed: 10375518152906970779
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: speckle
      base:
      - 160
      - 241
      - 229
      accent:
      - 219
      - 79
      - 141
      text: null
      seed: 10358224120607559375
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
  ambient: 0.3343169430834163
  diffuse: 0.7099137505181122
  direction:
  - 0.766369037330972
  - 0.23806618345529285
  - -1.0
  gain: 1.3788905543153107
objects:
- id: o0
  type: bottle-water
  at:
  - 0.6358843721448021
  - -0.13324956492552045
  yaw_deg: 25.26497944609178
  pictogram:
    task: hand-over
    size: 0.06500253869287825
    facing_deg: 154.2261813341181
    height: null
    tilt_deg: 9.961044404423847
- id: o1
  type: hairbrush
  at:
  - 0.43127983138856896
  - 0.07576637118567815
  yaw_deg: -6.421993597932548
  pictogram:
    task: brush
    size: 0.040049414959780975
    facing_deg: 186.99039171066914
    height: null
    tilt_deg: 5.8603725226519865
- id: o2
  type: cup-red
  at:
  - 0.4676970745282331
  - -0.17752637080023517
  yaw_deg: 17.95528509572327
  pictogram: null
- id: o3
  type: bottle-juice
  at:
  - 0.6211229076113254
  - 0.20543235868875165
  yaw_deg: -26.80571861504467
  pictogram:
    task: hand-over
    size: 0.055208412478811364
    facing_deg: 207.27806478900698
    height: null
    tilt_deg: 11.206311607061057
- id: o4
  type: bottle-juice
  at:
  - 0.7869828231885687
  - -0.04155019565800116
  yaw_deg: 22.228333114848134
  pictogram:
    task: place
    size: 0.06463465995348429
    facing_deg: 195.9215706676522
    height: null
    tilt_deg: 18.681566165611937
