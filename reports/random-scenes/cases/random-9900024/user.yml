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
  - 4.644888575767631
  - 6.709283498331022
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:starry_night.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: speckle
      base:
      - 127
      - 50
      - 194
      accent:
      - 129
      - 238
      - 178
      text: null
      seed: 2271435152070876475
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
  ambient: 0.5232630024459297
  diffuse: 0.45160779888489055
  direction:
  - -0.48990313214816655
  - 0.7814014196943131
  - -1.0
  gain: 0.5241470795734934
objects:
- id: o0
  type: cup-red
  at:
  - 0.5775360057522271
  - 0.40504395079504274
  yaw_deg: -29.459491585793657
  pictogram: null
- id: o1
  type: hairbrush
  at:
  - 0.3329596862440107
  - 0.04528562973309356
  yaw_deg: 1.3545813989595885
  pictogram: null
- id: o2
  type: mug-blue
  at:
  - 0.6388598153500338
  - -0.35809653833496996
  yaw_deg: -26.317656931194122
  pictogram:
    task: drink
    size: 0.052826584049885994
    facing_deg: 170.14286995456092
    height: null
    tilt_deg: 13.596404235833752
- id: o3
  type: hairbrush
  at:
  - 0.3875167236624991
  - -0.22642453898453826
  yaw_deg: 9.206496246946415
  pictogram: null
- id: o4
  type: mug-blue
  at:
  - 0.6397022781768223
  - 0.21313338008935503
  yaw_deg: -9.4542906282745
  pictogram:
    task: drink
    size: 0.06889765129657428
    facing_deg: 206.2657478529243
    height: null
    tilt_deg: 4.716532952628576
- id: o5
  type: bottle-juice
  at:
  - 0.6146513385191168
  - -0.024307508364996
  yaw_deg: 12.697478315525437
  pictogram:
    task: pick
    size: 0.04789788596070746
    facing_deg: 150.18781297409626
    height: null
    tilt_deg: 2.3578705277489576
- id: o6
  type: mug-white
  at:
  - 0.8392108105057605
  - 0.3397582331365695
  yaw_deg: 4.530557820638009
  pictogram:
    task: pick
    size: 0.051284493900072836
    facing_deg: 212.2281434745457
    height: null
    tilt_deg: 7.814139478741793
