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
      - 215
      - 119
      - 52
      accent:
      - 150
      - 90
      - 75
      text: null
      seed: 12969994833500498450
  repeat:
  - 4.3462133371744045
  - 6.277863709251918
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: skimage:grass.png
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: speckle
      base:
      - 163
      - 129
      - 57
      accent:
      - 26
      - 78
      - 77
      text: null
      seed: 14445105879674498091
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
  ambient: 0.5083767634739169
  diffuse: 0.6560481424575989
  direction:
  - 0.1805893197645002
  - 0.7928656719556455
  - -1.0
  gain: 0.8955386991542816
objects:
- id: o0
  type: bottle-juice
  at:
  - 0.3474228641597192
  - -0.17956772644234784
  yaw_deg: -15.09022725238767
  pictogram:
    task: switch-light
    size: 0.057416247786066354
    facing_deg: 157.57456584085583
    height: null
    tilt_deg: 0.4482891600488248
- id: o1
  type: lamp
  at:
  - 0.46563192825456623
  - 0.00047861564890565593
  yaw_deg: -25.229958959906668
  pictogram:
    task: switch-light
    size: 0.06409589655804185
    facing_deg: 159.02386848885573
    height: null
    tilt_deg: 5.769516845455511
- id: o2
  type: plate
  at:
  - 0.8029403197306838
  - -0.4133979008803487
  yaw_deg: 24.334836597117153
  pictogram:
    task: brush
    size: 0.06978789399485114
    facing_deg: 178.83160965788545
    height: null
    tilt_deg: 18.834427418357713
- id: o3
  type: bottle-water
  at:
  - 0.7859347322893961
  - 0.045057233500116214
  yaw_deg: -22.84653460957857
  pictogram:
    task: pick
    size: 0.05191669955818401
    facing_deg: 154.64946126497165
    height: null
    tilt_deg: 9.107869152571944
