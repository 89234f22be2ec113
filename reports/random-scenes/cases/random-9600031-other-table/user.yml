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
      - 169
      - 185
      - 29
      accent:
      - 155
      - 107
      - 35
      text: null
      seed: 1977490931145497931
  repeat:
  - 6.450481388879451
  - 9.317362006159208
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
      kind: wood
      base:
      - 65
      - 243
      - 198
      accent:
      - 148
      - 61
      - 220
      text: null
      seed: 816778442635626953
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:grass.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.47684655586709257
  diffuse: 0.576354002496155
  direction:
  - -0.5655051450709063
  - 0.20889803865791556
  - -1.0
  gain: 1.098652878990562
objects:
- id: o0
  type: cup-red
  at:
  - 0.36621461725487275
  - 0.4402714610645617
  yaw_deg: -19.794687647042434
  pictogram: null
- id: o1
  type: plate
  at:
  - 0.41044309742266233
  - 0.18898934226356962
  yaw_deg: -17.804572199433114
  pictogram: null
- id: o2
  type: apple
  at:
  - 0.3771083788424461
  - -0.25732981623883594
  yaw_deg: -21.823310009945743
  pictogram: null
- id: o3
  type: mug-blue
  at:
  - 0.8597013290291774
  - -0.3490139061052164
  yaw_deg: 21.18844197377917
  pictogram: null
- id: o4
  type: hairbrush
  at:
  - 0.6553897431622165
  - 0.1676072017595711
  yaw_deg: 29.423584570237516
  pictogram:
    task: scratch
    size: 0.05093941292416286
    facing_deg: 184.94154252160072
    height: null
    tilt_deg: 3.658338478045078
- id: o5
  type: mug-blue
  at:
  - 0.6569670425757866
  - -0.274822677298035
  yaw_deg: 17.904244978755443
  pictogram:
    task: place
    size: 0.048762255494931656
    facing_deg: 193.94513080987207
    height: null
    tilt_deg: 3.336381904760324
- id: o6
  type: mug-white
  at:
  - 0.8182780425887068
  - -0.14121159384392135
  yaw_deg: 12.320634162118523
  pictogram:
    task: pick
    size: 0.04252460358843393
    facing_deg: 159.65160568948525
    height: null
    tilt_deg: 16.939254877416587
