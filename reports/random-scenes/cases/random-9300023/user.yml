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
      - 65
      - 116
      - 208
      accent:
      - 171
      - 230
      - 34
      text: null
      seed: 10522909393963129088
  repeat:
  - 3.281886043964043
  - 4.740502063503618
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 113
      - 34
      - 66
      accent:
      - 157
      - 201
      - 67
      text: null
      seed: 1701750024298734562
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 156
      - 90
      - 178
      accent:
      - 134
      - 105
      - 223
      text: null
      seed: 12364028542322678207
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
  ambient: 0.6463148860113831
  diffuse: 0.4602019979383983
  direction:
  - -0.24846940325981814
  - -0.22676324361763844
  - -1.0
  gain: 0.939452062758484
objects:
- id: o0
  type: plate
  at:
  - 0.675425165584296
  - 0.19944399752764863
  yaw_deg: -20.58383944991597
  pictogram:
    task: pick
    size: 0.06361879807899339
    facing_deg: 177.2758682362309
    height: null
    tilt_deg: 7.1913529414077715
- id: o1
  type: mug-white
  at:
  - 0.4814090597954327
  - -0.3976341686172687
  yaw_deg: -10.191349281429794
  pictogram:
    task: drink
    size: 0.05699834523467895
    facing_deg: 212.70996613435526
    height: null
    tilt_deg: 17.762326525750602
- id: o2
  type: bottle-juice
  at:
  - 0.5054151215499822
  - 0.4417083326183228
  yaw_deg: -8.95505132444907
  pictogram: null
- id: o3
  type: mug-white
  at:
  - 0.6618552358276779
  - 0.03057727478202619
  yaw_deg: 19.86755762542508
  pictogram: null
- id: o4
  type: apple
  at:
  - 0.8468965061082984
  - -0.390769969343595
  yaw_deg: 16.878915317808193
  pictogram:
    task: brush
    size: 0.05407574628636001
    facing_deg: 199.3320359006857
    height: null
    tilt_deg: 11.430543877465812
- id: o5
  type: book
  at:
  - 0.7760902501362491
  - -0.15416527045735506
  yaw_deg: -19.815511018755135
  pictogram:
    task: place
    size: 0.0468683765980065
    facing_deg: 206.42678475843542
    height: null
    tilt_deg: 9.09784945900408
- id: o6
  type: hairbrush
  at:
  - 0.44995437161638907
  - 0.27951345525888954
  yaw_deg: -16.821216295303806
  pictogram:
    task: place
    size: 0.06521873632133096
    facing_deg: 174.79947903999837
    height: null
    tilt_deg: 14.128584481191888
- id: o7
  type: hairbrush
  at:
  - 0.5223396218893731
  - -0.23400185468033083
  yaw_deg: -2.083093416461889
  pictogram:
    task: scratch
    size: 0.06003085718122632
    facing_deg: 161.2256583251033
    height: null
    tilt_deg: 13.055593256579602
