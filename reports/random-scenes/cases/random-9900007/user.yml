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
  - 2.3534246688339397
  - 3.3993911883156906
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: stripes
      base:
      - 199
      - 65
      - 36
      accent:
      - 80
      - 38
      - 133
      text: null
      seed: 2225676750526408964
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 181
      - 243
      - 22
      accent:
      - 201
      - 225
      - 29
      text: null
      seed: 9778004392840709361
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
  ambient: 0.46175629035639343
  diffuse: 0.43661421466872297
  direction:
  - -0.7284521690150207
  - -0.019033968010611302
  - -1.0
  gain: 0.7846251257035904
objects:
- id: o0
  type: apple
  at:
  - 0.7520002801351375
  - 0.09242158405399081
  yaw_deg: -20.926680504170733
  pictogram: null
- id: o1
  type: mug-white
  at:
  - 0.42103973263806205
  - -0.21412578117259404
  yaw_deg: 1.501672135721975
  pictogram:
    task: drink
    size: 0.05754970469604624
    facing_deg: 196.3283069546605
    height: null
    tilt_deg: 1.0263120297007777
- id: o2
  type: book
  at:
  - 0.6458687938444211
  - 0.4373734205590927
  yaw_deg: 29.689887259132263
  pictogram:
    task: hand-over
    size: 0.051233683731448834
    facing_deg: 149.21459883674717
    height: null
    tilt_deg: 14.1413478538929
