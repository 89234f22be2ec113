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
      - 226
      - 103
      - 65
      accent:
      - 47
      - 80
      - 176
      text: null
      seed: 3878459870586224835
  repeat:
  - 3.6281360415067
  - 5.240640948843011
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
      kind: wood
      base:
      - 136
      - 102
      - 202
      accent:
      - 70
      - 108
      - 95
      text: null
      seed: 18180278297367466595
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: skimage:grass.png
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.4555646276720897
  diffuse: 0.5767997536926729
  direction:
  - -0.31144455345659666
  - -0.4116318416699922
  - -1.0
  gain: 0.8491330322655752
objects:
- id: o0
  type: book
  at:
  - 0.5654940074253716
  - -0.079742766449804
  yaw_deg: 16.517250037864038
  pictogram:
    task: place
    size: 0.06104307883175563
    facing_deg: 214.7448787571952
    height: null
    tilt_deg: 9.218070279187058
- id: o1
  type: spoon
  at:
  - 0.842480749458759
  - 0.08755908599365805
  yaw_deg: -10.67548916976562
  pictogram:
    task: brush
    size: 0.0450570810479589
    facing_deg: 205.4904012800599
    height: null
    tilt_deg: 11.425399791799627
- id: o2
  type: cup-red
  at:
  - 0.5377171001933064
  - 0.21934458924747455
  yaw_deg: -0.5630678380076226
  pictogram:
    task: fill-cup
    size: 0.058808756357992355
    facing_deg: 179.71492334909016
    height: null
    tilt_deg: 11.990247742162069
- id: o3
  type: mug-blue
  at:
  - 0.6307876948952386
  - -0.41485994222405376
  yaw_deg: 18.687016781185363
  pictogram:
    task: fill-cup
    size: 0.04400357561508953
    facing_deg: 168.79598529397072
    height: null
    tilt_deg: 2.7686537862343386
- id: o4
  type: bottle-water
  at:
  - 0.9133361325445761
  - -0.07069531986023812
  yaw_deg: -7.12172103011822
  pictogram:
    task: fill-cup
    size: 0.05207232595396438
    facing_deg: 184.0340333547811
    height: null
    tilt_deg: 16.97819172793995
- id: o5
  type: fork
  at:
  - 0.5654243105730227
  - 0.45211546633748495
  yaw_deg: 14.709145392601634
  pictogram:
    task: hand-over
    size: 0.06818287125633202
    facing_deg: 167.3814907210974
    height: null
    tilt_deg: 5.53084973438005
- id: o6
  type: spoon
  at:
  - 0.3489632685682212
  - -0.0954888159206349
  yaw_deg: 3.634766308099053
  pictogram:
    task: place
    size: 0.06782177779561513
    facing_deg: 201.11338330529995
    height: null
    tilt_deg: 1.7623090023862886
