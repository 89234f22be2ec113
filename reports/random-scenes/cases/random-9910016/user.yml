table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:blox.jpg
      crop: null
  repeat:
  - 7.497687050670395
  - 10.829992406523903
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:HappyFish.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: stripes
      base:
      - 228
      - 63
      - 58
      accent:
      - 132
      - 175
      - 199
      text: null
      seed: 5241044832850043140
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
  ambient: 0.48609589990466506
  diffuse: 0.28921189409329573
  direction:
  - -0.7877967813105884
  - -0.532828367024186
  - -1.0
  gain: 0.6093107914855903
objects:
- id: o0
  type: fork
  at:
  - 0.43735285411485375
  - 0.42678514799058914
  yaw_deg: 28.073272865478515
  pictogram:
    task: place
    size: 0.04643059749562101
    facing_deg: 156.65977177414004
    height: null
    tilt_deg: 8.407022181350388
- id: o1
  type: mug-white
  at:
  - 0.8193393323467866
  - -0.016188084854453867
  yaw_deg: -11.009303899647428
  pictogram:
    task: place
    size: 0.05042829330277972
    facing_deg: 157.625392956408
    height: null
    tilt_deg: 17.63809909393131
- id: o2
  type: cup-red
  at:
  - 0.8882890890725406
  - -0.22541487674690752
  yaw_deg: -21.58796098930331
  pictogram:
    task: place
    size: 0.06459278824262746
    facing_deg: 184.52503765596998
    height: null
    tilt_deg: 18.655102780578005
