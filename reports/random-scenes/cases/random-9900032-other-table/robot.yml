table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:grass.png
      crop: null
  repeat:
  - 9.125666542139355
  - 13.181518338645734
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 241
      - 67
      - 25
      accent:
      - 48
      - 156
      - 149
      text: null
      seed: 10691940460031307738
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 75
      - 68
      - 51
      accent:
      - 187
      - 207
      - 106
      text: null
      seed: 738028096176367471
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:blox.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.35013110006663284
  diffuse: 0.7466999464022659
  direction:
  - -0.1986358257616644
  - -0.7304900982755407
  - -1.0
  gain: 1.134313569783983
objects:
- id: o0
  type: bottle-water
  at:
  - 0.8389775899172056
  - -0.31837998799114225
  yaw_deg: 0.05922153640749883
  pictogram:
    task: brush
    size: 0.04554798126980856
    facing_deg: 145.30863274762223
    height: null
    tilt_deg: 6.632202605758377
- id: o1
  type: book
  at:
  - 0.5630631732592208
  - 0.11137730505914556
  yaw_deg: -13.739570445555152
  pictogram:
    task: hand-over
    size: 0.042348547193369
    facing_deg: 157.81717177983273
    height: null
    tilt_deg: 0.383307290481798
- id: o2
  type: mug-white
  at:
  - 0.8374015283895495
  - 0.2290318823501706
  yaw_deg: 11.108338498043068
  pictogram: null
- id: o3
  type: bottle-juice
  at:
  - 0.8604072095788724
  - -0.11829652166362555
  yaw_deg: -25.950143285189174
  pictogram: null
- id: o4
  type: bottle-water
  at:
  - 0.35685146642494264
  - -0.18376452120492814
  yaw_deg: -8.88514889911508
  pictogram: null
- id: o5
  type: mug-white
  at:
  - 0.738824946365412
  - 0.37863983836455867
  yaw_deg: -8.280525829062725
  pictogram:
    task: brush
    size: 0.06807612715467679
    facing_deg: 212.05844403183454
    height: null
    tilt_deg: 5.643752297463496
- id: o6
  type: mug-blue
  at:
  - 0.3595128044533081
  - 0.15393656857106894
  yaw_deg: -23.82474618382084
  pictogram:
    task: eat
    size: 0.06661189039811902
    facing_deg: 167.73100558537115
    height: null
    tilt_deg: 4.415595752659525
- id: o7
  type: mug-white
  at:
  - 0.6228616923878391
  - -0.08790134598570748
  yaw_deg: 15.257712744520994
  pictogram:
    task: switch-light
    size: 0.06916164934351869
    facing_deg: 190.1892906140546
    height: null
    tilt_deg: 2.0949191974787995
