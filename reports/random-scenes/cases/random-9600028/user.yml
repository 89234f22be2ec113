table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:butterfly.jpg
      crop: null
  repeat:
  - 6.375559239294036
  - 9.209141123424718
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: speckle
      base:
      - 247
      - 113
      - 62
      accent:
      - 206
      - 54
      - 140
      text: null
      seed: 5939211693752595337
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 242
      - 209
      - 29
      accent:
      - 32
      - 158
      - 240
      text: null
      seed: 12620626107772054882
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: skimage:gravel.png
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.6490811941979708
  diffuse: 0.4445207703227061
  direction:
  - -0.35165070789624553
  - 0.4379669056836164
  - -1.0
  gain: 0.9921206468197277
objects:
- id: o0
  type: plate
  at:
  - 0.47672093945754
  - 0.31588987054038936
  yaw_deg: 15.661389603646143
  pictogram:
    task: eat
    size: 0.052105821966504755
    facing_deg: 194.88754424170247
    height: null
    tilt_deg: 1.0951460903349863
- id: o1
  type: bottle-juice
  at:
  - 0.451455945608791
  - -0.08351668356143374
  yaw_deg: 19.86448427126146
  pictogram: null
- id: o2
  type: plate
  at:
  - 0.7540711476135942
  - -0.31280200138414
  yaw_deg: -6.177943234373441
  pictogram: null
- id: o3
  type: mug-white
  at:
  - 0.6764246493143525
  - -0.023057890440101137
  yaw_deg: -7.531774344591678
  pictogram:
    task: drink
    size: 0.06003863419737231
    facing_deg: 171.90438291059095
    height: null
    tilt_deg: 1.9150326602888068
- id: o4
  type: bottle-water
  at:
  - 0.3494875712250914
  - 0.4210957600879109
  yaw_deg: 20.785314269095807
  pictogram:
    task: pick
    size: 0.0569229341074935
    facing_deg: 206.02764748570624
    height: null
    tilt_deg: 2.582975881485754
- id: o5
  type: hairbrush
  at:
  - 0.90081690607362
  - -0.16154648152225268
  yaw_deg: -15.794582249405217
  pictogram:
    task: pick
    size: 0.06468127302950272
    facing_deg: 171.16812253985398
    height: null
    tilt_deg: 10.84590325401635
- id: o6
  type: lamp
  at:
  - 0.4971465153260459
  - -0.39266924793711055
  yaw_deg: 19.513219025178238
  pictogram:
    task: switch-light
    size: 0.06548631363765473
    facing_deg: 185.55284010897847
    height: null
    tilt_deg: 12.861192361325857
