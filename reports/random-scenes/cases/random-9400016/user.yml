table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:grass.png
      crop: null
  repeat:
  - 8.423432781059278
  - 12.16718068375229
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:blox.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 175
      - 159
      - 108
      accent:
      - 176
      - 35
      - 73
      text: null
      seed: 2798749507418970339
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
  ambient: 0.4991312670010935
  diffuse: 0.3818520745166111
  direction:
  - -0.4942408129540031
  - 0.5686589310761894
  - -1.0
  gain: 1.3791460379322573
objects:
- id: o0
  type: fork
  at:
  - 0.5714251291748794
  - 0.42149811850263713
  yaw_deg: -18.448667039454307
  pictogram:
    task: eat
    size: 0.04554719278092065
    facing_deg: 181.56065515369033
    height: null
    tilt_deg: 0.4348593824133573
- id: o1
  type: spoon
  at:
  - 0.3783722302612303
  - -0.2492546471937184
  yaw_deg: -28.722430856465245
  pictogram:
    task: eat
    size: 0.05232352936808616
    facing_deg: 167.8707765746013
    height: null
    tilt_deg: 5.083304026468869
- id: o2
  type: spoon
  at:
  - 0.39172193812584644
  - 0.09459146870512579
  yaw_deg: 29.047779764737754
  pictogram:
    task: eat
    size: 0.041477430279858986
    facing_deg: 193.4457528486049
    height: null
    tilt_deg: 19.419526571755092
- id: o3
  type: spoon
  at:
  - 0.6374840406578377
  - 0.05255783603706954
  yaw_deg: 28.338779867151402
  pictogram:
    task: pick
    size: 0.04716865143104809
    facing_deg: 208.5431994781806
    height: null
    tilt_deg: 5.926808062526758
- id: o4
  type: mug-white
  at:
  - 0.9105604097327634
  - 0.2192623585737893
  yaw_deg: 3.3869320183761147
  pictogram:
    task: pick
    size: 0.06577520064326885
    facing_deg: 161.12208811047634
    height: null
    tilt_deg: 2.315509691978117
- id: o5
  type: bottle-water
  at:
  - 0.8851798302772973
  - -0.07829923468594267
  yaw_deg: -29.04922002889235
  pictogram:
    task: pick
    size: 0.050404815556793534
    facing_deg: 149.15066810993244
    height: null
    tilt_deg: 5.79785485506481
- id: o6
  type: mug-blue
  at:
  - 0.46838660490229334
  - -0.063940627364097
  yaw_deg: 15.587282723622401
  pictogram: null
