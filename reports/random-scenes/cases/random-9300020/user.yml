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
      - 233
      - 80
      - 166
      accent:
      - 27
      - 113
      - 189
      text: null
      seed: 13984739806656423896
  repeat:
  - 3.6299080139585485
  - 5.243200464606792
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 64
      - 183
      - 123
      accent:
      - 59
      - 230
      - 84
      text: null
      seed: 5115643690929439909
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 234
      - 125
      - 183
      accent:
      - 127
      - 165
      - 186
      text: null
      seed: 14981715360414664509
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
  ambient: 0.4108564074167029
  diffuse: 0.5908778343052092
  direction:
  - 0.6718887260197366
  - -0.7376241396326627
  - -1.0
  gain: 0.7953193315731985
objects:
- id: o0
  type: bottle-water
  at:
  - 0.8783773614855284
  - 0.33894934907072677
  yaw_deg: -25.704231732882718
  pictogram:
    task: place
    size: 0.0603092559441749
    facing_deg: 151.60136669412657
    height: null
    tilt_deg: 11.408189953366223
- id: o1
  type: plate
  at:
  - 0.5021494339377119
  - 0.19816356891521547
  yaw_deg: -18.951524771380896
  pictogram:
    task: place
    size: 0.04682577935192505
    facing_deg: 190.42965068954078
    height: null
    tilt_deg: 13.5891530962178
- id: o2
  type: bottle-water
  at:
  - 0.7004238505673377
  - 0.2086039237543453
  yaw_deg: -4.799737789633824
  pictogram:
    task: eat
    size: 0.058134545171426556
    facing_deg: 183.48879903933883
    height: null
    tilt_deg: 8.9399643478741
- id: o3
  type: fork
  at:
  - 0.48393930104924016
  - -0.32622735453849816
  yaw_deg: -14.629892594684865
  pictogram:
    task: eat
    size: 0.05652203671819106
    facing_deg: 158.5251286880552
    height: null
    tilt_deg: 7.648535421645333
- id: o4
  type: hairbrush
  at:
  - 0.8740976601182082
  - -0.37935605042335996
  yaw_deg: 24.024740101797946
  pictogram:
    task: fill-cup
    size: 0.05331691640073177
    facing_deg: 163.71711811128236
    height: null
    tilt_deg: 15.15462222300259
- id: o5
  type: lamp
  at:
  - 0.9077904708362924
  - -0.17955313183107974
  yaw_deg: -22.694960727381694
  pictogram:
    task: switch-light
    size: 0.06824911247444954
    facing_deg: 209.00519332744324
    height: null
    tilt_deg: 10.827206867338779
