table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: speckle
      base:
      - 100
      - 183
      - 124
      accent:
      - 213
      - 85
      - 99
      text: null
      seed: 5078303682876793738
  repeat:
  - 9.567160964948163
  - 13.819232504925125
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: skimage:chelsea.png
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: speckle
      base:
      - 149
      - 65
      - 199
      accent:
      - 146
      - 233
      - 247
      text: null
      seed: 17643074066659882839
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:blox.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.5818817101500631
  diffuse: 0.5184444864662977
  direction:
  - 0.6543226494940495
  - 0.2665977797793644
  - -1.0
  gain: 0.8464491996931914
objects:
- id: o0
  type: cup-red
  at:
  - 0.8799564755727101
  - -0.13333757878087296
  yaw_deg: -0.9177764228534357
  pictogram:
    task: pick
    size: 0.05795299264176484
    facing_deg: 166.23406783372494
    height: null
    tilt_deg: 17.797694315006076
- id: o1
  type: tea-box
  at:
  - 0.628525306263971
  - 0.39263035762535364
  yaw_deg: 7.615053155536913
  pictogram:
    task: pick
    size: 0.05287491642303201
    facing_deg: 200.59553405228
    height: null
    tilt_deg: 19.477830912552395
- id: o2
  type: lamp
  at:
  - 0.4534281726774857
  - 0.3999324675568319
  yaw_deg: -24.3780930866699
  pictogram: null
- id: o3
  type: tea-box
  at:
  - 0.6189509750419787
  - -0.1512676318988393
  yaw_deg: -0.0932888754048875
  pictogram:
    task: hand-over
    size: 0.04625676742437382
    facing_deg: 170.89893226111718
    height: null
    tilt_deg: 7.559440673928242
- id: o4
  type: spoon
  at:
  - 0.8724800124856098
  - 0.09269438512872741
  yaw_deg: 2.251008390660175
  pictogram:
    task: place
    size: 0.0641593095413777
    facing_deg: 214.35728261211233
    height: null
    tilt_deg: 6.818280315097467
