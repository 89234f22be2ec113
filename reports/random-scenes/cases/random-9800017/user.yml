table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: speckle
      base:
      - 189
      - 44
      - 235
      accent:
      - 152
      - 197
      - 214
      text: null
      seed: 11760084123197081721
  repeat:
  - 8.686425228730574
  - 12.54705866372194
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
      - 173
      - 187
      - 118
      accent:
      - 52
      - 244
      - 243
      text: null
      seed: 13546757471481446304
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:HappyFish.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.5613317214971317
  diffuse: 0.6777612788981523
  direction:
  - -0.25797212358049393
  - -0.30088047182667704
  - -1.0
  gain: 0.7770014506526972
objects:
- id: o0
  type: fork
  at:
  - 0.7855027177226093
  - 0.041757623317620056
  yaw_deg: -2.8641458899536296
  pictogram:
    task: place
    size: 0.06855887500877189
    facing_deg: 146.21410572460323
    height: null
    tilt_deg: 1.620426036326883
- id: o1
  type: tea-box
  at:
  - 0.7935427826818332
  - -0.37116906525747706
  yaw_deg: 6.857288230534721
  pictogram: null
- id: o2
  type: plate
  at:
  - 0.3547450054829865
  - 0.12777698625770234
  yaw_deg: -16.066527400073085
  pictogram:
    task: place
    size: 0.06442217295781605
    facing_deg: 165.37829510302262
    height: null
    tilt_deg: 2.642705296391279
- id: o3
  type: apple
  at:
  - 0.7893675352772693
  - 0.37026099068507873
  yaw_deg: 19.745401497912837
  pictogram: null
- id: o4
  type: hairbrush
  at:
  - 0.48745585245418765
  - -0.2213365516308058
  yaw_deg: 7.316395970176885
  pictogram:
    task: pick
    size: 0.05760746304027392
    facing_deg: 191.39803263526102
    height: null
    tilt_deg: 18.501011978726094
- id: o5
  type: tea-box
  at:
  - 0.8876722949391211
  - 0.22841231867530631
  yaw_deg: -25.295261361803032
  pictogram:
    task: hand-over
    size: 0.05531519927643764
    facing_deg: 184.6007755173858
    height: null
    tilt_deg: 13.287686231224022
- id: o6
  type: cup-red
  at:
  - 0.4254468461675388
  - -0.4340946200651143
  yaw_deg: 24.161535974397125
  pictogram:
    task: drink
    size: 0.06588413418833913
    facing_deg: 169.26480276725255
    height: null
    tilt_deg: 10.391453910548766
