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
      - 53
      - 68
      - 242
      accent:
      - 202
      - 97
      - 163
      text: null
      seed: 5355331844689016660
  repeat:
  - 4.524818054503934
  - 6.535848300950127
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: speckle
      base:
      - 80
      - 48
      - 137
      accent:
      - 229
      - 187
      - 155
      text: null
      seed: 3529245477309799033
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 198
      - 231
      - 68
      accent:
      - 199
      - 142
      - 91
      text: null
      seed: 5813102954354850915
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
  ambient: 0.5163893201553929
  diffuse: 0.7340183108807148
  direction:
  - 0.20312713789587522
  - -0.132114296003633
  - -1.0
  gain: 0.6047404767236221
objects:
- id: o0
  type: book
  at:
  - 0.8633395614083172
  - 0.1902551454980345
  yaw_deg: 22.854404380631713
  pictogram:
    task: hand-over
    size: 0.04972559196700209
    facing_deg: 166.25413887342833
    height: null
    tilt_deg: 16.481373941318893
- id: o1
  type: spoon
  at:
  - 0.6973979297561909
  - 0.27698268651311125
  yaw_deg: -16.451555739027178
  pictogram:
    task: place
    size: 0.04504535017333634
    facing_deg: 213.19004432579172
    height: null
    tilt_deg: 14.337293134762232
- id: o2
  type: book
  at:
  - 0.8646070381845831
  - 0.36081654669943364
  yaw_deg: 11.581492033256126
  pictogram:
    task: place
    size: 0.06057874131135728
    facing_deg: 148.67173765332612
    height: null
    tilt_deg: 18.06030062831867
- id: o3
  type: plate
  at:
  - 0.35591227496967565
  - -0.2776245384644412
  yaw_deg: -20.325265618440078
  pictogram:
    task: eat
    size: 0.04691441207872807
    facing_deg: 191.73797225390103
    height: null
    tilt_deg: 7.15176422344284
- id: o4
  type: hairbrush
  at:
  - 0.5527567258810989
  - 0.14604963096529505
  yaw_deg: -16.918624093906807
  pictogram:
    task: pick
    size: 0.0589825717102494
    facing_deg: 201.94260868527294
    height: null
    tilt_deg: 13.013335357548836
- id: o5
  type: cup-red
  at:
  - 0.5652190824711204
  - -0.04720284552267451
  yaw_deg: 18.166137937637814
  pictogram: null
