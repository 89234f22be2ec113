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
      - 217
      - 29
      - 101
      accent:
      - 128
      - 244
      - 108
      text: null
      seed: 11036851368058059276
  repeat:
  - 2.068257418111086
  - 2.987482937271569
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
      kind: checks
      base:
      - 139
      - 40
      - 83
      accent:
      - 49
      - 125
      - 172
      text: null
      seed: 13392253392574987765
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:gravel.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.47532010078002057
  diffuse: 0.6598000039144013
  direction:
  - 0.5055977512423155
  - -0.7926916562472688
  - -1.0
  gain: 1.2103673430182322
objects:
- id: o0
  type: apple
  at:
  - 0.8755670524336963
  - 0.4137624233974531
  yaw_deg: 13.207035079892819
  pictogram: null
- id: o1
  type: fork
  at:
  - 0.42545256581359714
  - -0.36999226793639717
  yaw_deg: 15.181770461934562
  pictogram:
    task: pick
    size: 0.06070414784145209
    facing_deg: 175.29666381243686
    height: null
    tilt_deg: 9.310954652553193
- id: o2
  type: bottle-water
  at:
  - 0.6639026306587786
  - 0.4188136689904285
  yaw_deg: 9.582194624159335
  pictogram:
    task: place
    size: 0.06193725644690989
    facing_deg: 211.66538360411755
    height: null
    tilt_deg: 5.140750628349893
- id: o3
  type: fork
  at:
  - 0.6354922370151203
  - 0.015908814514405734
  yaw_deg: -5.486023404455196
  pictogram: null
- id: o4
  type: bottle-water
  at:
  - 0.46285563279610265
  - 0.24972474375262507
  yaw_deg: 11.961702192375135
  pictogram:
    task: hand-over
    size: 0.05553666374050446
    facing_deg: 166.8176222867963
    height: null
    tilt_deg: 8.06358072359159
