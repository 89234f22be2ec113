table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:messi5.jpg
      crop: null
  repeat:
  - 6.442909090457425
  - 9.306424241771836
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
      kind: checks
      base:
      - 178
      - 40
      - 169
      accent:
      - 192
      - 176
      - 25
      text: null
      seed: 1229861439973175860
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:butterfly.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.7093464058387572
  diffuse: 0.613434247374688
  direction:
  - -0.17168961809042993
  - 0.5584967319012379
  - -1.0
  gain: 0.9439276218084068
objects:
- id: o0
  type: lamp
  at:
  - 0.5667397709815768
  - -0.44111571929809873
  yaw_deg: 2.045221049677501
  pictogram:
    task: switch-light
    size: 0.048227779994210074
    facing_deg: 208.58798716226613
    height: null
    tilt_deg: 18.94413000053969
- id: o1
  type: hairbrush
  at:
  - 0.8992435910052108
  - -0.09026714630222915
  yaw_deg: 21.813711686291512
  pictogram:
    task: pick
    size: 0.06679997839494864
    facing_deg: 168.66994957515908
    height: null
    tilt_deg: 8.041408541009826
- id: o2
  type: bottle-water
  at:
  - 0.35066032870499014
  - -0.2210507349936303
  yaw_deg: -26.2107702751469
  pictogram:
    task: hand-over
    size: 0.0648026161374483
    facing_deg: 163.76783283653532
    height: null
    tilt_deg: 16.209339332210572
- id: o3
  type: book
  at:
  - 0.8418501267084677
  - -0.4194360505897608
  yaw_deg: -22.525971655291723
  pictogram:
    task: pick
    size: 0.052192417442394334
    facing_deg: 194.054311281479
    height: null
    tilt_deg: 5.949123037603066
- id: o4
  type: tea-box
  at:
  - 0.7486473861450276
  - 0.1899882562935747
  yaw_deg: 7.360431216038521
  pictogram:
    task: place
    size: 0.04078973815259078
    facing_deg: 182.52433362226998
    height: null
    tilt_deg: 10.646006662862382
- id: o5
  type: mug-blue
  at:
  - 0.441489020989789
  - 0.08615980373277346
  yaw_deg: -5.43021909079652
  pictogram:
    task: drink
    size: 0.05278157318003501
    facing_deg: 192.17842876936703
    height: null
    tilt_deg: 10.103932590840245
