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
      - 211
      - 24
      - 222
      accent:
      - 157
      - 237
      - 247
      text: null
      seed: 16995550152318851500
  repeat:
  - 6.4410361622374825
  - 9.303718901009697
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:messi5.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 189
      - 20
      - 244
      accent:
      - 242
      - 88
      - 99
      text: null
      seed: 9798837553589135497
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:starry_night.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.3568598571799599
  diffuse: 0.5050160739350271
  direction:
  - 0.6855959467155224
  - -0.5221162310236196
  - -1.0
  gain: 0.6290416390716218
objects:
- id: o0
  type: fork
  at:
  - 0.42717347945040873
  - 0.25095849876948634
  yaw_deg: 15.253962909616874
  pictogram:
    task: place
    size: 0.05257353298310558
    facing_deg: 184.78355183638877
    height: null
    tilt_deg: 4.381392287363983
- id: o1
  type: mug-white
  at:
  - 0.5981364136185046
  - -0.08203428892551733
  yaw_deg: -8.888368334955384
  pictogram:
    task: place
    size: 0.04028027449291811
    facing_deg: 186.77663019736002
    height: null
    tilt_deg: 14.353710969216822
- id: o2
  type: mug-blue
  at:
  - 0.8690345049458023
  - -0.17037091804830215
  yaw_deg: -25.445719740031603
  pictogram:
    task: hand-over
    size: 0.05767652768457336
    facing_deg: 195.26573415578667
    height: null
    tilt_deg: 15.194975440586953
- id: o3
  type: hairbrush
  at:
  - 0.733378533454738
  - 0.2483956017345136
  yaw_deg: 1.5143579791182624
  pictogram:
    task: scratch
    size: 0.05504209939449848
    facing_deg: 157.9364774800861
    height: null
    tilt_deg: 17.7810697027266
- id: o4
  type: fork
  at:
  - 0.5148617085627691
  - 0.4374436668009583
  yaw_deg: -27.645944797328678
  pictogram:
    task: eat
    size: 0.06495510474653265
    facing_deg: 177.86268864562965
    height: null
    tilt_deg: 3.4429225520978823
- id: o5
  type: hairbrush
  at:
  - 0.389468209047615
  - -0.2729699487093827
  yaw_deg: 3.9691062082153223
  pictogram:
    task: place
    size: 0.04966885318772876
    facing_deg: 181.84764590390122
    height: null
    tilt_deg: 13.539320796210998
- id: o6
  type: bottle-water
  at:
  - 0.7173592547705094
  - -0.3290188957528649
  yaw_deg: -13.13677372459107
  pictogram: null
