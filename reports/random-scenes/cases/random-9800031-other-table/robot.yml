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
  - 2.8060733383741425
  - 4.053217044318206
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: skimage:grass.png
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: speckle
      base:
      - 237
      - 172
      - 128
      accent:
      - 104
      - 35
      - 158
      text: null
      seed: 7363756944566792902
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
  ambient: 0.45331421613952627
  diffuse: 0.6873200582110432
  direction:
  - 0.5800221457579331
  - -0.2676673801992614
  - -1.0
  gain: 0.9222952160221395
objects:
- id: o0
  type: hairbrush
  at:
  - 0.7250344468791637
  - -0.2327608470395918
  yaw_deg: 9.436971531083586
  pictogram:
    task: stop
    size: 0.054464477101398664
    facing_deg: 152.6406928541751
    height: null
    tilt_deg: 11.51205568993591
- id: o1
  type: book
  at:
  - 0.8785195502220018
  - -0.07913504763094013
  yaw_deg: -18.65908564998492
  pictogram: null
- id: o2
  type: tea-box
  at:
  - 0.3768926964689643
  - 0.17497092289997376
  yaw_deg: 19.278697404094828
  pictogram:
    task: hand-over
    size: 0.0621344562777299
    facing_deg: 203.49618361535227
    height: null
    tilt_deg: 12.160103223701576
- id: o3
  type: fork
  at:
  - 0.6816147801347621
  - 0.38478803082718793
  yaw_deg: 21.38664200601206
  pictogram:
    task: hand-over
    size: 0.06932697407524355
    facing_deg: 196.81286324302548
    height: null
    tilt_deg: 12.37580354257049
