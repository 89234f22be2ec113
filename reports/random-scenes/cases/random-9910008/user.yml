table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: checks
      base:
      - 132
      - 73
      - 126
      accent:
      - 165
      - 183
      - 61
      text: null
      seed: 8216586049106444825
  repeat:
  - 6.463096204408631
  - 9.335583406368022
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 183
      - 200
      - 33
      accent:
      - 88
      - 204
      - 155
      text: null
      seed: 8875774204063940426
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: wood
      base:
      - 55
      - 80
      - 29
      accent:
      - 180
      - 182
      - 192
      text: null
      seed: 14448258294761087155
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
  ambient: 0.5569967171088647
  diffuse: 0.5584162791329005
  direction:
  - 0.35966582063269814
  - -0.11731436410601748
  - -1.0
  gain: 0.9181226415648518
objects:
- id: o0
  type: tea-box
  at:
  - 0.5288157151993134
  - -0.3091490587322905
  yaw_deg: 17.258885344046277
  pictogram:
    task: place
    size: 0.06822565345262974
    facing_deg: 157.26262915961706
    height: null
    tilt_deg: 11.950513545240984
- id: o1
  type: book
  at:
  - 0.5169551301825082
  - 0.3999190186188985
  yaw_deg: -22.693270138366127
  pictogram:
    task: place
    size: 0.06085654596294464
    facing_deg: 161.71746460157632
    height: null
    tilt_deg: 19.941842939066582
- id: o2
  type: bottle-water
  at:
  - 0.33782027498915385
  - -0.038431357314347464
  yaw_deg: -17.17753465768024
  pictogram:
    task: pick
    size: 0.06787363921360394
    facing_deg: 146.58342531162037
    height: null
    tilt_deg: 8.369245036436421
- id: o3
  type: cup-red
  at:
  - 0.5888455048632687
  - 0.13642289780542854
  yaw_deg: 3.4006674580408998
  pictogram: null
- id: o4
  type: tea-box
  at:
  - 0.7392688057639519
  - 0.05001449549126624
  yaw_deg: -27.479455931678377
  pictogram:
    task: place
    size: 0.0657414872661918
    facing_deg: 173.4257854050188
    height: null
    tilt_deg: 14.57778853279326
- id: o5
  type: book
  at:
  - 0.33437395406986187
  - 0.4087783488526038
  yaw_deg: -11.460624477528611
  pictogram:
    task: pick
    size: 0.043980212186370826
    facing_deg: 190.15947283241388
    height: null
    tilt_deg: 0.06049813912520019
