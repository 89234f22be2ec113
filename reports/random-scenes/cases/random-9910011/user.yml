table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: checks
      base:
      - 42
      - 202
      - 91
      accent:
      - 59
      - 206
      - 242
      text: null
      seed: 10730004001370462312
  repeat:
  - 8.426037490758825
  - 12.170943042207192
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 203
      - 211
      - 135
      accent:
      - 81
      - 249
      - 159
      text: null
      seed: 3232699177304245484
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 113
      - 219
      - 86
      accent:
      - 198
      - 82
      - 241
      text: null
      seed: 865137510179862253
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
  ambient: 0.3949992136078687
  diffuse: 0.5617259540814799
  direction:
  - -0.756499446039187
  - -0.7694447892699916
  - -1.0
  gain: 0.8632734135527365
objects:
- id: o0
  type: plate
  at:
  - 0.4332630178475494
  - 0.22779457070380993
  yaw_deg: 4.920975943415897
  pictogram:
    task: pick
    size: 0.06521480448580723
    facing_deg: 188.51250550850827
    height: null
    tilt_deg: 16.40301376603587
- id: o1
  type: plate
  at:
  - 0.749085966957849
  - -0.34077443038112887
  yaw_deg: 16.57334673953504
  pictogram:
    task: pick
    size: 0.06278887315972619
    facing_deg: 187.61791318095618
    height: null
    tilt_deg: 14.330922591903988
- id: o2
  type: cup-red
  at:
  - 0.4467696611549198
  - -0.17871952240041394
  yaw_deg: -7.306008527395932
  pictogram:
    task: pick
    size: 0.04917156092911103
    facing_deg: 180.7596972631747
    height: null
    tilt_deg: 15.715772013488643
- id: o3
  type: book
  at:
  - 0.5942926351113333
  - -0.26150410792677914
  yaw_deg: 9.296239325734142
  pictogram:
    task: hand-over
    size: 0.0407704749988557
    facing_deg: 199.85356180542982
    height: null
    tilt_deg: 2.423976160190522
- id: o4
  type: spoon
  at:
  - 0.9151726861881555
  - 0.06525818836633271
  yaw_deg: -0.4568965734257162
  pictogram:
    task: eat
    size: 0.05193506572230875
    facing_deg: 206.1995686068245
    height: null
    tilt_deg: 16.429941608727713
- id: o5
  type: spoon
  at:
  - 0.4315060309834271
  - 0.4111654804685868
  yaw_deg: 27.43563650386602
  pictogram:
    task: place
    size: 0.0459224476487441
    facing_deg: 178.13818524225292
    height: null
    tilt_deg: 9.788149676005178
- id: o6
  type: spoon
  at:
  - 0.6040759632443538
  - 0.4393273311829578
  yaw_deg: 18.064062778808307
  pictogram:
    task: pick
    size: 0.06794974025205705
    facing_deg: 149.78029349534006
    height: null
    tilt_deg: 17.474085214078432
