table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:gravel.png
      crop: null
  repeat:
  - 3.12340192493582
  - 4.511580558240629
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: skimage:chelsea.png
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: checks
      base:
      - 126
      - 117
      - 238
      accent:
      - 89
      - 84
      - 22
      text: null
      seed: 8307310973630027507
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
  ambient: 0.45369123257466226
  diffuse: 0.6500486192242654
  direction:
  - 0.47295214823799725
  - -0.48917195161364013
  - -1.0
  gain: 0.7187950230041119
objects:
- id: o0
  type: tea-box
  at:
  - 0.548298644843864
  - -0.029210823517645146
  yaw_deg: -7.950627305381325
  pictogram:
    task: hand-over
    size: 0.06207173995822725
    facing_deg: 154.30998673777657
    height: null
    tilt_deg: 10.9400137241342
- id: o1
  type: bottle-juice
  at:
  - 0.4299489778105028
  - -0.37922283725237976
  yaw_deg: 1.124959296328889
  pictogram:
    task: pick
    size: 0.04866957875643622
    facing_deg: 188.53020218054894
    height: null
    tilt_deg: 2.4379942304144953
- id: o2
  type: mug-white
  at:
  - 0.540496079119017
  - 0.18425935212973332
  yaw_deg: 26.625001604253946
  pictogram:
    task: hand-over
    size: 0.06279841788028333
    facing_deg: 209.50108294597717
    height: null
    tilt_deg: 2.3038391346737885
- id: o3
  type: hairbrush
  at:
  - 0.7691664809553553
  - -0.1573310156724651
  yaw_deg: -3.759300527246296
  pictogram:
    task: hand-over
    size: 0.054823446982019394
    facing_deg: 210.397472181274
    height: null
    tilt_deg: 9.315611284550634
