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
      - 39
      - 110
      - 186
      accent:
      - 77
      - 208
      - 173
      text: null
      seed: 11490310220744000689
  repeat:
  - 8.426640088854603
  - 12.171813461678871
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: skimage:grass.png
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: checks
      base:
      - 210
      - 39
      - 228
      accent:
      - 50
      - 194
      - 206
      text: null
      seed: 17428124127005103700
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:butterfly.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.47192448232608214
  diffuse: 0.5233593104528341
  direction:
  - -0.5040460366515795
  - -0.23702704149677556
  - -1.0
  gain: 0.748439007560117
objects:
- id: o0
  type: bottle-juice
  at:
  - 0.7167438610072004
  - 0.03601392152978411
  yaw_deg: -10.85030292972515
  pictogram:
    task: hand-over
    size: 0.04754573547757293
    facing_deg: 177.46841914129413
    height: null
    tilt_deg: 4.221442354931724
- id: o1
  type: book
  at:
  - 0.3869801706178915
  - 0.010445265206417887
  yaw_deg: -23.43442953506812
  pictogram:
    task: pick
    size: 0.04560139705462846
    facing_deg: 190.51889764417024
    height: null
    tilt_deg: 17.868432363778055
- id: o2
  type: book
  at:
  - 0.5785584019454916
  - -0.337581897816082
  yaw_deg: -19.763153821730782
  pictogram:
    task: pick
    size: 0.06984317204424763
    facing_deg: 214.55089716869122
    height: null
    tilt_deg: 9.885330111086104
- id: o3
  type: tea-box
  at:
  - 0.7484656532878856
  - 0.24427503958735627
  yaw_deg: 18.483014464949328
  pictogram:
    task: pick
    size: 0.0450950605487061
    facing_deg: 145.66842520099843
    height: null
    tilt_deg: 8.768778203816234
- id: o4
  type: mug-blue
  at:
  - 0.5826060032199233
  - 0.4056353959117196
  yaw_deg: -7.8483578720367255
  pictogram:
    task: place
    size: 0.05160261598762628
    facing_deg: 165.24509406596337
    height: null
    tilt_deg: 15.45080494766391
- id: o5
  type: cup-red
  at:
  - 0.4103799853265915
  - 0.43512014610919914
  yaw_deg: -3.2992725973307238
  pictogram:
    task: hand-over
    size: 0.05927392536338033
    facing_deg: 170.74178418503104
    height: null
    tilt_deg: 10.716627443749944
- id: o6
  type: hairbrush
  at:
  - 0.5483547875860699
  - -0.022984856579761282
  yaw_deg: 18.68612835394319
  pictogram:
    task: pick
    size: 0.04673642171915426
    facing_deg: 150.31065693758458
    height: null
    tilt_deg: 19.673129068480023
