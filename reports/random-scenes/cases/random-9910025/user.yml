table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:HappyFish.jpg
      crop: null
  repeat:
  - 6.768125195658046
  - 9.776180838172733
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: stripes
      base:
      - 194
      - 201
      - 190
      accent:
      - 214
      - 55
      - 158
      text: null
      seed: 2375942338946698783
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 124
      - 48
      - 119
      accent:
      - 147
      - 146
      - 28
      text: null
      seed: 16583818610635755419
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:chelsea.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.3727931440340387
  diffuse: 0.5144278719277995
  direction:
  - -0.271772761462843
  - -0.3266426924444769
  - -1.0
  gain: 0.5424735113973569
objects:
- id: o0
  type: mug-blue
  at:
  - 0.535776547278465
  - 0.4321930964862487
  yaw_deg: 27.98100293487969
  pictogram: null
- id: o1
  type: lamp
  at:
  - 0.4005497659230475
  - 0.1133096200451929
  yaw_deg: -21.686394962922844
  pictogram:
    task: switch-light
    size: 0.06714941176072951
    facing_deg: 154.98774647177805
    height: null
    tilt_deg: 11.59109669199558
- id: o2
  type: book
  at:
  - 0.769378972137161
  - -0.39865101615547793
  yaw_deg: 2.247503961620822
  pictogram:
    task: pick
    size: 0.05870878738687232
    facing_deg: 182.271112229946
    height: null
    tilt_deg: 2.8011198545156235
- id: o3
  type: bottle-water
  at:
  - 0.6088356303839639
  - -0.2553525531083549
  yaw_deg: -14.401529810729494
  pictogram:
    task: place
    size: 0.04503834299048303
    facing_deg: 187.8093766476969
    height: null
    tilt_deg: 0.7659898753944017
