table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:blox.jpg
      crop: null
  repeat:
  - 8.834798198732381
  - 12.761375175946773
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
      kind: wood
      base:
      - 155
      - 234
      - 96
      accent:
      - 182
      - 231
      - 68
      text: null
      seed: 8684204749741865796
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
  ambient: 0.5586062809851681
  diffuse: 0.34041369937754984
  direction:
  - -0.651943768603379
  - 0.5431823901886255
  - -1.0
  gain: 1.1295520839407247
objects:
- id: o0
  type: apple
  at:
  - 0.7569632034504268
  - 0.40988730586365546
  yaw_deg: -4.525694728451061
  pictogram: null
- id: o1
  type: bottle-juice
  at:
  - 0.3759124487925059
  - -0.2792087023964844
  yaw_deg: -10.38936115396217
  pictogram:
    task: place
    size: 0.06932149518290598
    facing_deg: 200.4838089795894
    height: null
    tilt_deg: 13.747019178055284
- id: o2
  type: bottle-water
  at:
  - 0.641364129693609
  - -0.06350462054357663
  yaw_deg: 11.134231615281408
  pictogram:
    task: hand-over
    size: 0.05082810245305617
    facing_deg: 149.97767000899145
    height: null
    tilt_deg: 12.440470118556735
