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
  - 7.3294867001155914
  - 10.58703634461141
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: skimage:gravel.png
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: wood
      base:
      - 52
      - 135
      - 120
      accent:
      - 238
      - 55
      - 238
      text: null
      seed: 18363245336642228121
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:starry_night.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.5277498167207071
  diffuse: 0.6628787685275748
  direction:
  - -0.09090228474089912
  - -0.45950533838213625
  - -1.0
  gain: 0.9010684919453823
objects:
- id: o0
  type: tea-box
  at:
  - 0.8012328546167785
  - 0.13605403006926134
  yaw_deg: 14.218826912016212
  pictogram:
    task: pick
    size: 0.04382290935770966
    facing_deg: 149.4366495868439
    height: null
    tilt_deg: 11.530179666163756
- id: o1
  type: mug-blue
  at:
  - 0.704011325446393
  - -0.30099149711369183
  yaw_deg: -1.5805492254629492
  pictogram:
    task: pick
    size: 0.06648995723448743
    facing_deg: 154.01340685584188
    height: null
    tilt_deg: 10.963018113252678
- id: o2
  type: fork
  at:
  - 0.4011527766954395
  - -0.023120453388861418
  yaw_deg: -4.910431774935169
  pictogram:
    task: place
    size: 0.04987569012730211
    facing_deg: 161.82721948993867
    height: null
    tilt_deg: 0.40914043490127394
