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
  - 5.17974672668651
  - 7.481856382991626
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: skimage:chelsea.png
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 101
      - 95
      - 69
      accent:
      - 139
      - 176
      - 244
      text: null
      seed: 16735337428290912297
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
  ambient: 0.5487429315474456
  diffuse: 0.48104182829675374
  direction:
  - 0.5965671718768359
  - 0.615968522052017
  - -1.0
  gain: 0.9176901683915706
objects:
- id: o0
  type: bottle-water
  at:
  - 0.532132299147555
  - 0.19744327452599528
  yaw_deg: 14.881357905597582
  pictogram:
    task: brush
    size: 0.04904943204277228
    facing_deg: 205.69849357541628
    height: null
    tilt_deg: 2.3265308240155447
- id: o1
  type: fork
  at:
  - 0.9058478613083927
  - 0.45387876722601955
  yaw_deg: 28.929682601954994
  pictogram: null
- id: o2
  type: cup-red
  at:
  - 0.6372688873598831
  - 0.44688301968703326
  yaw_deg: -20.490680762751474
  pictogram:
    task: brush
    size: 0.05893780558444092
    facing_deg: 204.8665301781336
    height: null
    tilt_deg: 19.9982040333462
- id: o3
  type: spoon
  at:
  - 0.34329483024129154
  - -0.18936598498904764
  yaw_deg: -5.119560029601217
  pictogram:
    task: eat
    size: 0.06820981549591158
    facing_deg: 171.2369342631479
    height: null
    tilt_deg: 18.672688656243174
- id: o4
  type: plate
  at:
  - 0.41846411620155555
  - 0.37899153816028125
  yaw_deg: -23.20338863625901
  pictogram:
    task: eat
    size: 0.0610823450327843
    facing_deg: 204.78890760509876
    height: null
    tilt_deg: 3.6671830917237846
- id: o5
  type: fork
  at:
  - 0.808176142926981
  - 0.24987370309571377
  yaw_deg: -15.430643995527697
  pictogram:
    task: scratch
    size: 0.05841546244809977
    facing_deg: 153.0108597993683
    height: null
    tilt_deg: 10.52987574992728
