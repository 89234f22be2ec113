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
      - 138
      - 128
      - 199
      accent:
      - 43
      - 76
      - 111
      text: null
      seed: 4987886483528724229
  repeat:
  - 5.774769658465408
  - 8.341333951116699
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: skimage:grass.png
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: wood
      base:
      - 96
      - 93
      - 210
      accent:
      - 43
      - 113
      - 192
      text: null
      seed: 16018688695901880687
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:blox.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.4538088339201306
  diffuse: 0.8822205772780636
  direction:
  - -0.7696690651488081
  - -0.15842048393736652
  - -1.0
  gain: 0.5151338540528114
objects:
- id: o0
  type: plate
  at:
  - 0.5835155023678043
  - 0.27235902060271505
  yaw_deg: -7.787189059358717
  pictogram:
    task: pick
    size: 0.052755621985502404
    facing_deg: 175.358876247041
    height: null
    tilt_deg: 16.937416469408436
- id: o1
  type: apple
  at:
  - 0.35249724349952044
  - -0.10159591848556988
  yaw_deg: 12.801837020657942
  pictogram: null
- id: o2
  type: spoon
  at:
  - 0.8357144605513416
  - 0.2881798896890188
  yaw_deg: -8.844797257782496
  pictogram:
    task: pick
    size: 0.05331179506768556
    facing_deg: 178.2711211178293
    height: null
    tilt_deg: 19.1068539952624
- id: o3
  type: lamp
  at:
  - 0.6835263363348195
  - -0.42359332192152704
  yaw_deg: -24.14269627908257
  pictogram:
    task: switch-light
    size: 0.05784035922576534
    facing_deg: 214.76495588008834
    height: null
    tilt_deg: 17.623128950503894
