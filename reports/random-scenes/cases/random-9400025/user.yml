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
  - 5.258884167867906
  - 7.5961660202536425
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 81
      - 105
      - 113
      accent:
      - 64
      - 67
      - 188
      text: null
      seed: 17650690409464112882
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 152
      - 157
      - 210
      accent:
      - 167
      - 177
      - 211
      text: null
      seed: 14003818490476728477
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:blox.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.34519114054589145
  diffuse: 0.4276862289464767
  direction:
  - 0.1984093321841982
  - -0.708258946872061
  - -1.0
  gain: 0.7195256781542387
objects:
- id: o0
  type: bottle-juice
  at:
  - 0.3469163569025748
  - -0.23900332146544573
  yaw_deg: -17.155683928209676
  pictogram: null
- id: o1
  type: bottle-juice
  at:
  - 0.6400658476452912
  - -0.05848613224447785
  yaw_deg: 20.60542042366029
  pictogram:
    task: hand-over
    size: 0.04897196738907986
    facing_deg: 183.52087137497716
    height: null
    tilt_deg: 8.452574433606252
- id: o2
  type: lamp
  at:
  - 0.7712293318687944
  - -0.26334715894909644
  yaw_deg: 1.0516345197213504
  pictogram:
    task: switch-light
    size: 0.05218350623731579
    facing_deg: 180.27668346831814
    height: null
    tilt_deg: 5.819513865950023
- id: o3
  type: cup-red
  at:
  - 0.568154575097238
  - 0.18278721776463103
  yaw_deg: -23.934432052158453
  pictogram:
    task: hand-over
    size: 0.05898659621889931
    facing_deg: 208.96836619772378
    height: null
    tilt_deg: 18.89757659907687
- id: o4
  type: lamp
  at:
  - 0.7542080677082013
  - 0.23421801068367767
  yaw_deg: -7.158604716859397
  pictogram: null
