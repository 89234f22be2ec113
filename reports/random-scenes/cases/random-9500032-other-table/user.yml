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
      - 207
      - 115
      - 63
      accent:
      - 45
      - 155
      - 150
      text: null
      seed: 13164286880793463850
  repeat:
  - 8.211956009554347
  - 11.861714236022946
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:starry_night.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: wood
      base:
      - 31
      - 75
      - 179
      accent:
      - 117
      - 115
      - 199
      text: null
      seed: 10037349613048682856
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:grass.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.32870094624179835
  diffuse: 0.4631033062322067
  direction:
  - -0.7580194505757452
  - 0.1900084121257567
  - -1.0
  gain: 0.5277455475602804
objects:
- id: o0
  type: mug-white
  at:
  - 0.7736672826373161
  - 0.36760198954635115
  yaw_deg: 15.974824263715895
  pictogram:
    task: pick
    size: 0.047103699702524045
    facing_deg: 161.86569955567435
    height: null
    tilt_deg: 6.272687541363746
- id: o1
  type: bottle-juice
  at:
  - 0.49221699568142063
  - 0.2383655496090092
  yaw_deg: -25.20307093155779
  pictogram: null
- id: o2
  type: bottle-water
  at:
  - 0.7376688003958292
  - 0.1708596444391291
  yaw_deg: 12.930329448044553
  pictogram:
    task: place
    size: 0.04986821687336281
    facing_deg: 192.72821322255527
    height: null
    tilt_deg: 12.775167319472093
- id: o3
  type: mug-blue
  at:
  - 0.6522875484133325
  - -0.06114793191910853
  yaw_deg: 25.622818674469855
  pictogram:
    task: pick
    size: 0.0523567814585607
    facing_deg: 209.32720168928233
    height: null
    tilt_deg: 0.9980090216892368
