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
      - 114
      - 134
      - 169
      accent:
      - 150
      - 185
      - 152
      text: null
      seed: 601844977373349540
  repeat:
  - 4.494465062980854
  - 6.492005090972345
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:HappyFish.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: speckle
      base:
      - 162
      - 91
      - 64
      accent:
      - 177
      - 185
      - 140
      text: null
      seed: 5039738731938652803
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: skimage:chelsea.png
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.432255457274584
  diffuse: 0.7152511528078191
  direction:
  - -0.6166359143398741
  - 0.38167510081810074
  - -1.0
  gain: 1.058950405903151
objects:
- id: o0
  type: hairbrush
  at:
  - 0.7047498511457719
  - 0.37521607843132954
  yaw_deg: -2.201664195592464
  pictogram:
    task: scratch
    size: 0.059354368822464955
    facing_deg: 209.09655370731133
    height: null
    tilt_deg: 13.478702417254107
- id: o1
  type: lamp
  at:
  - 0.808733419894146
  - 0.10281798419801352
  yaw_deg: 0.1830996420461588
  pictogram:
    task: switch-light
    size: 0.0642801841890469
    facing_deg: 162.85202856721233
    height: null
    tilt_deg: 17.00094348358377
- id: o2
  type: plate
  at:
  - 0.6092499616187065
  - -0.30963572326186406
  yaw_deg: 12.785468653922386
  pictogram:
    task: pick
    size: 0.053951575120250436
    facing_deg: 202.21427473668845
    height: null
    tilt_deg: 5.792771229648168
- id: o3
  type: lamp
  at:
  - 0.523434452472113
  - 0.20525041880334982
  yaw_deg: -13.438530611591265
  pictogram:
    task: switch-light
    size: 0.04793850198428058
    facing_deg: 171.59386929294845
    height: null
    tilt_deg: 8.656959612496117
