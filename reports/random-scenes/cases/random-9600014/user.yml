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
  - 8.53883514973455
  - 12.333872994061018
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
      - 228
      - 44
      - 205
      accent:
      - 101
      - 99
      - 226
      text: null
      seed: 15891190793532818382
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
  ambient: 0.581640097424255
  diffuse: 0.29923324605741725
  direction:
  - 0.022549253014878756
  - 0.3576117401989378
  - -1.0
  gain: 0.6407711884139969
objects:
- id: o0
  type: plate
  at:
  - 0.8098321334932417
  - 0.25949948473899237
  yaw_deg: -9.535502019516684
  pictogram:
    task: place
    size: 0.0631863100611915
    facing_deg: 150.4378990901048
    height: null
    tilt_deg: 8.320439791705141
- id: o1
  type: lamp
  at:
  - 0.6410123119881891
  - 0.32193304816480145
  yaw_deg: -13.359096141335442
  pictogram:
    task: switch-light
    size: 0.048446811767524356
    facing_deg: 194.92173601432782
    height: null
    tilt_deg: 8.601502478168989
- id: o2
  type: plate
  at:
  - 0.3660271703039558
  - 0.21412041436226242
  yaw_deg: 11.615847213004784
  pictogram:
    task: pick
    size: 0.06627545788370162
    facing_deg: 163.56442455035463
    height: null
    tilt_deg: 7.621846149684619
- id: o3
  type: lamp
  at:
  - 0.5570950184610028
  - -0.30526026183052934
  yaw_deg: -17.96535870979913
  pictogram: null
- id: o4
  type: spoon
  at:
  - 0.8811741620697489
  - -0.3653365856310915
  yaw_deg: 5.2112279592487525
  pictogram:
    task: eat
    size: 0.04593174391339172
    facing_deg: 174.22705680647715
    height: null
    tilt_deg: 5.674526112291631
- id: o5
  type: hairbrush
  at:
  - 0.36385079936387504
  - -0.02979574531696585
  yaw_deg: 4.854205751343933
  pictogram:
    task: place
    size: 0.0553215709559324
    facing_deg: 212.77812943327717
    height: null
    tilt_deg: 1.1275266785142524
- id: o6
  type: apple
  at:
  - 0.5126423828389023
  - 0.14207953351633532
  yaw_deg: -17.59231353258778
  pictogram: null
- id: o7
  type: cup-red
  at:
  - 0.6097409644261862
  - -0.13237002971180464
  yaw_deg: -25.01659235872394
  pictogram:
    task: drink
    size: 0.05036205680514344
    facing_deg: 188.5580863922891
    height: null
    tilt_deg: 8.599319037089522
