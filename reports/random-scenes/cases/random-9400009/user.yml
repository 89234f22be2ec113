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
  - 4.448758975330055
  - 6.425985186587857
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:HappyFish.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 203
      - 222
      - 78
      accent:
      - 211
      - 20
      - 182
      text: null
      seed: 1471203968882529866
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
  ambient: 0.4015890692435507
  diffuse: 0.8404920121836434
  direction:
  - -0.7231243270249217
  - 0.633848105142836
  - -1.0
  gain: 0.8224535070552091
objects:
- id: o0
  type: fork
  at:
  - 0.38471527636698927
  - -0.15540369915557967
  yaw_deg: 10.396550769173977
  pictogram:
    task: pick
    size: 0.04066681756765287
    facing_deg: 165.6885248412146
    height: null
    tilt_deg: 13.939854442207618
- id: o1
  type: lamp
  at:
  - 0.7418109182371366
  - -0.1739623199933655
  yaw_deg: 21.05026115725976
  pictogram:
    task: switch-light
    size: 0.046994161822828964
    facing_deg: 211.46598383166872
    height: null
    tilt_deg: 11.160197822006426
- id: o2
  type: plate
  at:
  - 0.5788136761621107
  - 0.10747147693215747
  yaw_deg: 3.5188221271057003
  pictogram:
    task: place
    size: 0.06409631602863756
    facing_deg: 158.3357523299996
    height: null
    tilt_deg: 13.042111021113572
- id: o3
  type: plate
  at:
  - 0.6348597398105013
  - -0.44745450280514626
  yaw_deg: 3.858799770463257
  pictogram:
    task: place
    size: 0.05933666179225082
    facing_deg: 145.06091071822124
    height: null
    tilt_deg: 1.5600333594938132
- id: o4
  type: mug-white
  at:
  - 0.5006714755933763
  - -0.3035951229707676
  yaw_deg: 6.064242169441471
  pictogram:
    task: drink
    size: 0.05360624870194518
    facing_deg: 189.61777930794244
    height: null
    tilt_deg: 9.861843179649163
- id: o5
  type: bottle-juice
  at:
  - 0.8619080016968589
  - 0.24174469797633666
  yaw_deg: 6.987869456196904
  pictogram:
    task: pick
    size: 0.04881276772769294
    facing_deg: 208.93274383400356
    height: null
    tilt_deg: 8.2665021796725
- id: o6
  type: lamp
  at:
  - 0.6017169960003546
  - 0.28756787127666694
  yaw_deg: 21.69209257580161
  pictogram:
    task: switch-light
    size: 0.04495446308330647
    facing_deg: 155.84603953940933
    height: null
    tilt_deg: 12.23984145826281
- id: o7
  type: cup-red
  at:
  - 0.3405430111003103
  - -0.3169826202153358
  yaw_deg: 19.015188089377027
  pictogram:
    task: drink
    size: 0.06862106190791466
    facing_deg: 188.49187080126305
    height: null
    tilt_deg: 0.8103845168370949
