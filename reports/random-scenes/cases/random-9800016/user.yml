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
      - 191
      - 180
      - 162
      accent:
      - 170
      - 20
      - 238
      text: null
      seed: 3501744174015755621
  repeat:
  - 3.6840985792676992
  - 5.321475725608899
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:butterfly.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 194
      - 134
      - 57
      accent:
      - 230
      - 46
      - 103
      text: null
      seed: 15142844306213489836
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: skimage:chelsea.png
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.6759421008947214
  diffuse: 0.7188009805544223
  direction:
  - -0.3630042622650699
  - -0.10725387920235752
  - -1.0
  gain: 0.7208553149770799
objects:
- id: o0
  type: plate
  at:
  - 0.6050757687314562
  - -0.12382336782994781
  yaw_deg: -22.547773869229765
  pictogram: null
- id: o1
  type: book
  at:
  - 0.6350142926365369
  - 0.27563146642704783
  yaw_deg: -4.33628029877875
  pictogram:
    task: place
    size: 0.06144398735330983
    facing_deg: 147.7318989313371
    height: null
    tilt_deg: 19.544251768076265
- id: o2
  type: plate
  at:
  - 0.8096443440833142
  - -0.29457815829199635
  yaw_deg: 1.9330812100485986
  pictogram:
    task: place
    size: 0.06269455890713976
    facing_deg: 203.60576131356868
    height: null
    tilt_deg: 8.58974089357146
- id: o3
  type: fork
  at:
  - 0.45999181864699623
  - 0.19675948995582815
  yaw_deg: 29.782068796313617
  pictogram:
    task: pick
    size: 0.04563513639343644
    facing_deg: 160.50247438744776
    height: null
    tilt_deg: 8.428008669186408
- id: o4
  type: mug-blue
  at:
  - 0.7815162980552705
  - 0.03289276655647449
  yaw_deg: 20.821332119341726
  pictogram:
    task: pick
    size: 0.06557370324915895
    facing_deg: 158.11961316146392
    height: null
    tilt_deg: 4.796675086233071
- id: o5
  type: mug-blue
  at:
  - 0.39712220584350716
  - -0.44214691459062616
  yaw_deg: -23.664832630110013
  pictogram:
    task: drink
    size: 0.047635035912989114
    facing_deg: 205.2157156510535
    height: null
    tilt_deg: 7.819683004449907
- id: o6
  type: mug-white
  at:
  - 0.7973489370109292
  - 0.23483899279966458
  yaw_deg: 24.773042742706437
  pictogram:
    task: place
    size: 0.05709423320046764
    facing_deg: 196.4906633171806
    height: null
    tilt_deg: 11.701664895557663
- id: o7
  type: mug-blue
  at:
  - 0.8303228493152158
  - 0.4522445561591839
  yaw_deg: 18.24483588646305
  pictogram: null
