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
  - 8.530666777124281
  - 12.322074233623963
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
      kind: wood
      base:
      - 23
      - 200
      - 235
      accent:
      - 39
      - 62
      - 132
      text: null
      seed: 4172666991354736913
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:messi5.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.3855461516649152
  diffuse: 0.7333270083563679
  direction:
  - -0.14489417173237307
  - 0.7505830057366267
  - -1.0
  gain: 0.9251086975601742
objects:
- id: o0
  type: bottle-water
  at:
  - 0.3411592082689611
  - -0.1527438068329742
  yaw_deg: -7.478389459272741
  pictogram:
    task: place
    size: 0.05783278424112456
    facing_deg: 212.14563556046045
    height: null
    tilt_deg: 0.5714835390266604
- id: o1
  type: plate
  at:
  - 0.7487224105278079
  - -0.15258754201610292
  yaw_deg: -19.663129456733344
  pictogram:
    task: place
    size: 0.0694126488627487
    facing_deg: 203.26763998848674
    height: null
    tilt_deg: 15.553867729067981
- id: o2
  type: mug-blue
  at:
  - 0.8618456587845291
  - 0.2953872596185511
  yaw_deg: -17.270005661823575
  pictogram: null
