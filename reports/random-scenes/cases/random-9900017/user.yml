table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: wood
      base:
      - 48
      - 86
      - 48
      accent:
      - 124
      - 178
      - 149
      text: null
      seed: 16885359223949347028
  repeat:
  - 9.649484335485079
  - 13.938144040145115
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: skimage:gravel.png
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 48
      - 112
      - 215
      accent:
      - 191
      - 222
      - 220
      text: null
      seed: 1980806528998086917
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: skimage:gravel.png
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.671361967880319
  diffuse: 0.4010883935403781
  direction:
  - 0.7316745668079356
  - 0.26728273941177894
  - -1.0
  gain: 0.6889476982415174
objects:
- id: o0
  type: fork
  at:
  - 0.5684109249396969
  - 0.21261268947923667
  yaw_deg: -4.765148864474121
  pictogram:
    task: place
    size: 0.0557700043827841
    facing_deg: 146.90344040100268
    height: null
    tilt_deg: 5.312779560088625
- id: o1
  type: mug-blue
  at:
  - 0.4605923504480268
  - -0.05433510596807559
  yaw_deg: 23.75419911919994
  pictogram:
    task: drink
    size: 0.05687320960843652
    facing_deg: 153.44185575214345
    height: null
    tilt_deg: 7.481607152636003
- id: o2
  type: fork
  at:
  - 0.4202556341367685
  - -0.26109338480503624
  yaw_deg: 26.634532196720905
  pictogram:
    task: place
    size: 0.05913741022240529
    facing_deg: 213.36228290217838
    height: null
    tilt_deg: 12.091769522591909
