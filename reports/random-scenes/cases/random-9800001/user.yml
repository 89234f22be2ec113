table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:gravel.png
      crop: null
  repeat:
  - 9.441264626593732
  - 13.637382238413169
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
      kind: stripes
      base:
      - 66
      - 165
      - 133
      accent:
      - 165
      - 25
      - 93
      text: null
      seed: 6488382858966391883
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:gravel.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.40805054188041434
  diffuse: 0.844644603072561
  direction:
  - 0.5025752664768113
  - 0.6675639710163439
  - -1.0
  gain: 1.2117603037231286
objects:
- id: o0
  type: plate
  at:
  - 0.7785017775600944
  - 0.15492047412648394
  yaw_deg: 4.989939375295741
  pictogram: null
- id: o1
  type: tea-box
  at:
  - 0.7772375120647729
  - -0.19313276623043146
  yaw_deg: -5.575106393556798
  pictogram:
    task: pick
    size: 0.047760498245289225
    facing_deg: 148.387219882931
    height: null
    tilt_deg: 0.7435368772094009
- id: o2
  type: bottle-water
  at:
  - 0.7250527675866923
  - -0.3925842925891276
  yaw_deg: 10.385277924608694
  pictogram:
    task: pick
    size: 0.05675980849202933
    facing_deg: 163.1302588120465
    height: null
    tilt_deg: 1.5425580098980918
- id: o3
  type: book
  at:
  - 0.3810630404772365
  - 0.08122578709397993
  yaw_deg: -5.284479597353542
  pictogram: null
- id: o4
  type: mug-blue
  at:
  - 0.3530397012832174
  - 0.2628371740126602
  yaw_deg: 15.724764776300205
  pictogram:
    task: hand-over
    size: 0.061066183040405654
    facing_deg: 204.9699144080138
    height: null
    tilt_deg: 1.8741548845233513
- id: o5
  type: plate
  at:
  - 0.6295471321755188
  - 0.4465021690037956
  yaw_deg: -14.676461955974588
  pictogram:
    task: eat
    size: 0.06220383506163506
    facing_deg: 167.0466656459221
    height: null
    tilt_deg: 0.005238471586070936
- id: o6
  type: bottle-juice
  at:
  - 0.41791282621842823
  - -0.3909582270257592
  yaw_deg: -15.013874893358246
  pictogram:
    task: pick
    size: 0.05243341657201558
    facing_deg: 188.02090731453688
    height: null
    tilt_deg: 18.01819547030748
