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
      - 242
      - 172
      - 55
      accent:
      - 236
      - 215
      - 28
      text: null
      seed: 14725018866512654518
  repeat:
  - 7.84291266640153
  - 11.328651629246654
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:messi5.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: checks
      base:
      - 47
      - 112
      - 21
      accent:
      - 67
      - 31
      - 136
      text: null
      seed: 1031147351654263356
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:butterfly.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.4572594996724953
  diffuse: 0.5262962187590601
  direction:
  - 0.13380352748025426
  - -0.6414415143175134
  - -1.0
  gain: 0.7077257322629954
objects:
- id: o0
  type: bottle-water
  at:
  - 0.7659398667560018
  - -0.1206933255400064
  yaw_deg: -5.2619651327975205
  pictogram: null
- id: o1
  type: cup-red
  at:
  - 0.33308800001707767
  - -0.21826591412321017
  yaw_deg: -27.651889637040796
  pictogram: null
- id: o2
  type: mug-white
  at:
  - 0.5607764163675697
  - 0.32370217906210397
  yaw_deg: -11.70906838736514
  pictogram:
    task: pick
    size: 0.061826719883323236
    facing_deg: 149.94406970934145
    height: null
    tilt_deg: 6.781098735764375
- id: o3
  type: mug-blue
  at:
  - 0.9075699320631687
  - 0.3254476850767904
  yaw_deg: 4.828242481799812
  pictogram:
    task: pick
    size: 0.06796347955446198
    facing_deg: 170.07906931389667
    height: null
    tilt_deg: 13.494452083678565
- id: o4
  type: book
  at:
  - 0.5163521700131531
  - -0.34143150886199314
  yaw_deg: 27.7077938841743
  pictogram:
    task: pick
    size: 0.05677034444822342
    facing_deg: 146.8910549144565
    height: null
    tilt_deg: 19.75321356993785
