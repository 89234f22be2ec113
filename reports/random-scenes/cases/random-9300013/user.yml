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
      - 97
      - 153
      - 23
      accent:
      - 27
      - 86
      - 226
      text: null
      seed: 1501607221893949916
  repeat:
  - 4.589520986719201
  - 6.629308091927735
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 159
      - 22
      - 212
      accent:
      - 243
      - 106
      - 120
      text: null
      seed: 10327336174763520106
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 222
      - 109
      - 96
      accent:
      - 89
      - 111
      - 20
      text: null
      seed: 222408888346714594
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
  ambient: 0.49211546746347884
  diffuse: 0.7490315170574836
  direction:
  - -0.7621029935048252
  - -0.33463761226781447
  - -1.0
  gain: 1.177075355108088
objects:
- id: o0
  type: lamp
  at:
  - 0.8299028327195209
  - -0.013540916822159145
  yaw_deg: -25.61113266012038
  pictogram:
    task: drink
    size: 0.04182023784463023
    facing_deg: 195.18334127562747
    height: null
    tilt_deg: 6.959516007646691
- id: o1
  type: lamp
  at:
  - 0.3815848176689427
  - -0.020732183940935924
  yaw_deg: 5.39111023240519
  pictogram:
    task: drink
    size: 0.05233731439300607
    facing_deg: 189.66012132158713
    height: null
    tilt_deg: 10.372910761488626
- id: o2
  type: book
  at:
  - 0.5896688089889218
  - 0.3132744157538876
  yaw_deg: -19.638079265843857
  pictogram:
    task: drink
    size: 0.052999072819479576
    facing_deg: 202.21063975730394
    height: null
    tilt_deg: 11.755554908378564
- id: o3
  type: tea-box
  at:
  - 0.8679550509153764
  - -0.3675655481132118
  yaw_deg: -27.998724341233242
  pictogram: null
- id: o4
  type: cup-red
  at:
  - 0.5795556570702545
  - 0.039385180850229955
  yaw_deg: -8.093120352786265
  pictogram:
    task: place
    size: 0.06591607648585568
    facing_deg: 181.52358709037065
    height: null
    tilt_deg: 17.53225400186649
- id: o5
  type: tea-box
  at:
  - 0.6734901024293269
  - -0.09943328745941887
  yaw_deg: 26.540232082312762
  pictogram: null
