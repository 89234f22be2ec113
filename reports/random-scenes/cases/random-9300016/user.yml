table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:blox.jpg
      crop: null
  repeat:
  - 6.2491458325854925
  - 9.026543980401268
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: skimage:chelsea.png
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: speckle
      base:
      - 22
      - 226
      - 152
      accent:
      - 217
      - 175
      - 161
      text: null
      seed: 2802848375131884790
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:starry_night.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.34852140486016886
  diffuse: 0.32328228579867424
  direction:
  - 0.2201086607458307
  - -0.6180577489513912
  - -1.0
  gain: 1.1197768605904543
objects:
- id: o0
  type: spoon
  at:
  - 0.8748154391394739
  - 0.45342062360512636
  yaw_deg: 9.099836108781652
  pictogram:
    task: fill-cup
    size: 0.04345895205768682
    facing_deg: 156.3887537946377
    height: null
    tilt_deg: 1.711817742444648
- id: o1
  type: cup-red
  at:
  - 0.7242543883453234
  - 0.039144115439369735
  yaw_deg: -18.484186035067047
  pictogram:
    task: fill-cup
    size: 0.058692726760743635
    facing_deg: 157.54124239012265
    height: null
    tilt_deg: 2.1789898896081095
- id: o2
  type: bottle-water
  at:
  - 0.46855345074074833
  - -0.15374970934527293
  yaw_deg: 29.989856603899035
  pictogram: null
- id: o3
  type: lamp
  at:
  - 0.8645277869425764
  - -0.3691814104571831
  yaw_deg: 8.080876102550043
  pictogram:
    task: pick
    size: 0.052328400177394346
    facing_deg: 183.4362613036016
    height: null
    tilt_deg: 7.588096268326079
