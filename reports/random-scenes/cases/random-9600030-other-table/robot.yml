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
      - 218
      - 52
      - 30
      accent:
      - 69
      - 247
      - 247
      text: null
      seed: 17186510188069061454
  repeat:
  - 3.5182421614915835
  - 5.0819053443767315
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: stripes
      base:
      - 28
      - 21
      - 126
      accent:
      - 96
      - 40
      - 50
      text: null
      seed: 5789832384933124436
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 234
      - 204
      - 61
      accent:
      - 22
      - 50
      - 213
      text: null
      seed: 11710463048674366858
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:butterfly.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.36886730259626815
  diffuse: 0.3039957444787362
  direction:
  - -0.7659202655139812
  - -0.4955771451851192
  - -1.0
  gain: 1.1427264518770488
objects:
- id: o0
  type: plate
  at:
  - 0.6768526361193875
  - -0.3599574790949214
  yaw_deg: 23.11053088429182
  pictogram:
    task: pick
    size: 0.04141462834979726
    facing_deg: 172.9306645720585
    height: null
    tilt_deg: 17.001975112283006
- id: o1
  type: hairbrush
  at:
  - 0.5016399412023607
  - -0.3346426206545006
  yaw_deg: 12.030682440283641
  pictogram:
    task: eat
    size: 0.06762061418227036
    facing_deg: 156.29409638183114
    height: null
    tilt_deg: 8.349540040788916
- id: o2
  type: apple
  at:
  - 0.7886851343999417
  - -0.09779646197946708
  yaw_deg: -1.3109959978059536
  pictogram:
    task: fill-cup
    size: 0.058969961459420656
    facing_deg: 205.68600996978796
    height: null
    tilt_deg: 8.288741181388342
