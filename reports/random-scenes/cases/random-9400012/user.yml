table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: wood
      base:
      - 233
      - 74
      - 131
      accent:
      - 83
      - 243
      - 237
      text: null
      seed: 94023594893735534
  repeat:
  - 5.780362453464209
  - 8.349412432781634
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: skimage:gravel.png
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 116
      - 76
      - 58
      accent:
      - 134
      - 55
      - 145
      text: null
      seed: 10287967279495528528
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:starry_night.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.4952822771669373
  diffuse: 0.648542838615228
  direction:
  - -0.7408746506647671
  - 0.0411219324442893
  - -1.0
  gain: 0.9919056919601952
objects:
- id: o0
  type: lamp
  at:
  - 0.5791336543594049
  - -0.027867021269513882
  yaw_deg: -25.191322592916915
  pictogram: null
- id: o1
  type: cup-red
  at:
  - 0.8329877241823246
  - -0.04143012866139753
  yaw_deg: 18.806182472450253
  pictogram:
    task: hand-over
    size: 0.06818829876467052
    facing_deg: 149.6604213935135
    height: null
    tilt_deg: 19.243087931085306
- id: o2
  type: book
  at:
  - 0.8935958890387313
  - 0.20017257929404464
  yaw_deg: -3.624225731404863
  pictogram:
    task: hand-over
    size: 0.06122930354617713
    facing_deg: 197.73532990618926
    height: null
    tilt_deg: 12.216737851892606
- id: o3
  type: spoon
  at:
  - 0.4588617803768381
  - -0.2014556292684334
  yaw_deg: -10.83744477407982
  pictogram:
    task: pick
    size: 0.05115949061170176
    facing_deg: 204.8590592415499
    height: null
    tilt_deg: 4.0243339327954475
