table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:HappyFish.jpg
      crop: null
  repeat:
  - 3.5671746258164507
  - 5.152585570623762
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 215
      - 215
      - 229
      accent:
      - 86
      - 52
      - 89
      text: null
      seed: 2518967804201037546
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 132
      - 52
      - 166
      accent:
      - 180
      - 218
      - 70
      text: null
      seed: 1826094671874902706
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
  ambient: 0.3039852629032424
  diffuse: 0.4455591973260668
  direction:
  - -0.523319877132371
  - -0.09789103610486871
  - -1.0
  gain: 0.769420683946481
objects:
- id: o0
  type: cup-red
  at:
  - 0.7070889571714345
  - 0.13485192929866807
  yaw_deg: 21.307251972620854
  pictogram:
    task: place
    size: 0.0417068291982223
    facing_deg: 176.34523263926874
    height: null
    tilt_deg: 16.619576634889242
- id: o1
  type: bottle-juice
  at:
  - 0.9013351010690447
  - 0.24171749637720794
  yaw_deg: 19.77699219907604
  pictogram: null
- id: o2
  type: bottle-water
  at:
  - 0.39966805635452085
  - 0.418966579445131
  yaw_deg: 11.146788669711775
  pictogram:
    task: hand-over
    size: 0.05059258958682733
    facing_deg: 172.78418872003982
    height: null
    tilt_deg: 14.780053323474673
- id: o3
  type: mug-blue
  at:
  - 0.3791224794578399
  - 0.1976606818526288
  yaw_deg: -17.871502351967248
  pictogram:
    task: place
    size: 0.067997274534053
    facing_deg: 170.12597182781465
    height: null
    tilt_deg: 3.1332297195116965
