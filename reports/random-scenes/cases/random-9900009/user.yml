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
      - 74
      - 148
      - 169
      accent:
      - 240
      - 238
      - 213
      text: null
      seed: 15630597448781044334
  repeat:
  - 8.70639748969772
  - 12.575907485118929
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
      - 27
      - 28
      - 226
      accent:
      - 165
      - 223
      - 136
      text: null
      seed: 16281377018915036095
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:messi5.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.40351750907994943
  diffuse: 0.48309852302093204
  direction:
  - 0.1807462971307171
  - -0.19541892222197288
  - -1.0
  gain: 0.5294375968298516
objects:
- id: o0
  type: bottle-juice
  at:
  - 0.8578480037196401
  - 0.1301230397941449
  yaw_deg: 0.9891158982749815
  pictogram:
    task: hand-over
    size: 0.06324359523614462
    facing_deg: 208.18414699576715
    height: null
    tilt_deg: 4.430535393845978
- id: o1
  type: lamp
  at:
  - 0.685645650678443
  - -0.2033556627523251
  yaw_deg: -4.591221407825774
  pictogram:
    task: switch-light
    size: 0.05302783396641739
    facing_deg: 176.78008883379096
    height: null
    tilt_deg: 12.019507087698393
- id: o2
  type: mug-white
  at:
  - 0.3779395121442826
  - 0.4307382592966484
  yaw_deg: -26.847769271887678
  pictogram:
    task: hand-over
    size: 0.05934814557285861
    facing_deg: 184.65915302225304
    height: null
    tilt_deg: 13.956706100882332
- id: o3
  type: bottle-water
  at:
  - 0.4224049735002857
  - 0.27203576657713463
  yaw_deg: -3.9763938881416934
  pictogram: null
- id: o4
  type: fork
  at:
  - 0.6249363561509901
  - -0.023156049444723516
  yaw_deg: -24.76214423273047
  pictogram:
    task: pick
    size: 0.05695953919931561
    facing_deg: 166.07269731374805
    height: null
    tilt_deg: 0.7365731281798249
- id: o5
  type: apple
  at:
  - 0.34436833047381804
  - -0.126672447389416
  yaw_deg: 25.301603759120866
  pictogram: null
- id: o6
  type: bottle-water
  at:
  - 0.8964251909415764
  - -0.13533449036405706
  yaw_deg: -19.468866322020443
  pictogram:
    task: hand-over
    size: 0.043564965336795436
    facing_deg: 156.6138617881123
    height: null
    tilt_deg: 19.590474877640695
- id: o7
  type: mug-white
  at:
  - 0.7082854839197673
  - 0.21595666881636993
  yaw_deg: -7.530870670577514
  pictogram:
    task: hand-over
    size: 0.059372276951915715
    facing_deg: 196.1179272904276
    height: null
    tilt_deg: 14.721617837705399
