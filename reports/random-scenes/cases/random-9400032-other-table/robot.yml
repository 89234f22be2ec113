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
      - 192
      - 168
      - 208
      accent:
      - 27
      - 33
      - 81
      text: null
      seed: 4895511564977908131
  repeat:
  - 7.673551027792504
  - 11.084018151255838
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
      - 245
      - 26
      - 69
      accent:
      - 87
      - 65
      - 169
      text: null
      seed: 14477938366432978389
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
  ambient: 0.511744768315328
  diffuse: 0.6475663366470085
  direction:
  - -0.3459266903484437
  - -0.062441363712189335
  - -1.0
  gain: 1.206560769200585
objects:
- id: o0
  type: tea-box
  at:
  - 0.8317583227307591
  - 0.15166146504696565
  yaw_deg: -27.321043067454653
  pictogram:
    task: eat
    size: 0.05403931420846126
    facing_deg: 195.51818410484452
    height: null
    tilt_deg: 16.344870599908088
- id: o1
  type: fork
  at:
  - 0.5027782803362171
  - -0.349558131878542
  yaw_deg: 23.438501985218608
  pictogram:
    task: pick
    size: 0.057901751482713475
    facing_deg: 174.33516425388243
    height: null
    tilt_deg: 3.585326815318437
- id: o2
  type: plate
  at:
  - 0.7176314765690013
  - -0.26314788447807874
  yaw_deg: 6.139126958763576
  pictogram:
    task: drink
    size: 0.05082013286362934
    facing_deg: 206.6535322432308
    height: null
    tilt_deg: 13.73329273399872
- id: o3
  type: spoon
  at:
  - 0.6021049280586274
  - 0.39960869326489523
  yaw_deg: -8.849262871244377
  pictogram:
    task: drink
    size: 0.06619641097477988
    facing_deg: 162.55042599181857
    height: null
    tilt_deg: 8.719581962184888
- id: o4
  type: bottle-juice
  at:
  - 0.63063486142644
  - -0.05327425954548542
  yaw_deg: 6.420200260313635
  pictogram:
    task: fill-cup
    size: 0.05931339509208673
    facing_deg: 204.66478175708812
    height: null
    tilt_deg: 5.092681369793075
