table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:starry_night.jpg
      crop: null
  repeat:
  - 9.13077941111792
  - 13.188903593836997
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: stripes
      base:
      - 45
      - 212
      - 30
      accent:
      - 241
      - 175
      - 196
      text: null
      seed: 5480274862107491161
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 209
      - 113
      - 183
      accent:
      - 180
      - 65
      - 219
      text: null
      seed: 2250888352196519358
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
  ambient: 0.41293824571260157
  diffuse: 0.668942771490515
  direction:
  - 0.706004583507891
  - 0.30974257975091857
  - -1.0
  gain: 1.198500546003752
objects:
- id: o0
  type: cup-red
  at:
  - 0.6044500579585822
  - -0.0353592542170536
  yaw_deg: 27.286916711707057
  pictogram:
    task: eat
    size: 0.0435155112399085
    facing_deg: 150.14855396929184
    height: null
    tilt_deg: 10.81151933568005
- id: o1
  type: lamp
  at:
  - 0.6632183937646614
  - 0.34684374747945323
  yaw_deg: 6.177832673198104
  pictogram:
    task: eat
    size: 0.06292408875505005
    facing_deg: 207.01306483163012
    height: null
    tilt_deg: 6.698493214370629
- id: o2
  type: tea-box
  at:
  - 0.6940627786939321
  - 0.15991815136195697
  yaw_deg: -11.87955394782496
  pictogram:
    task: hand-over
    size: 0.06463084263332285
    facing_deg: 179.37394456155593
    height: null
    tilt_deg: 3.8892820661948635
- id: o3
  type: lamp
  at:
  - 0.5693663326052729
  - -0.2817138886558381
  yaw_deg: -7.025677594603124
  pictogram:
    task: pick
    size: 0.06565296376166088
    facing_deg: 166.2974448150633
    height: null
    tilt_deg: 18.845348954301034
- id: o4
  type: mug-white
  at:
  - 0.39961454301489263
  - -0.31480614878600105
  yaw_deg: 27.13769793748017
  pictogram: null
- id: o5
  type: book
  at:
  - 0.5038492185378083
  - -0.44460443694577156
  yaw_deg: -12.275501333470473
  pictogram:
    task: place
    size: 0.05800781475475074
    facing_deg: 199.25046164995933
    height: null
    tilt_deg: 5.5371170545006665
