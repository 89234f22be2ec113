table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:HappyFish.jpg
      crop: null
  repeat:
  - 9.00710242840523
  - 13.010259063251997
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: skimage:chelsea.png
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: wood
      base:
      - 129
      - 56
      - 93
      accent:
      - 208
      - 69
      - 129
      text: null
      seed: 3083184833952168122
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
  ambient: 0.5352210479836992
  diffuse: 0.5612967439415544
  direction:
  - -0.37779118761551694
  - 0.7385398151918154
  - -1.0
  gain: 1.1943050591457531
objects:
- id: o0
  type: apple
  at:
  - 0.5027190561761288
  - 0.08324617926447786
  yaw_deg: 29.55027252405913
  pictogram: null
- id: o1
  type: bottle-juice
  at:
  - 0.5589711799410052
  - -0.2621195323012521
  yaw_deg: -14.831716667473898
  pictogram:
    task: place
    size: 0.06486241842065742
    facing_deg: 200.42327753202375
    height: null
    tilt_deg: 12.239483624761371
- id: o2
  type: fork
  at:
  - 0.7310051721692483
  - 0.2166338562690366
  yaw_deg: -8.915390173300224
  pictogram:
    task: place
    size: 0.060386022904665396
    facing_deg: 157.4067547827746
    height: null
    tilt_deg: 10.095307926212698
- id: o3
  type: mug-white
  at:
  - 0.7403008424258217
  - -0.13338256550123534
  yaw_deg: -17.19904290606934
  pictogram:
    task: hand-over
    size: 0.06625837930686568
    facing_deg: 175.33932040259756
    height: null
    tilt_deg: 3.2343163516671014
- id: o4
  type: plate
  at:
  - 0.5723284067654754
  - 0.25233330331838183
  yaw_deg: 28.20342954994311
  pictogram:
    task: eat
    size: 0.05244993517799422
    facing_deg: 167.6073385867711
    height: null
    tilt_deg: 14.158403392172513
- id: o5
  type: spoon
  at:
  - 0.7768976399316392
  - 0.4285416363928935
  yaw_deg: -15.946695534214413
  pictogram:
    task: eat
    size: 0.06920849068002947
    facing_deg: 194.73123694032802
    height: null
    tilt_deg: 4.664391832213135
- id: o6
  type: cup-red
  at:
  - 0.9042219151415383
  - -0.18109925141964386
  yaw_deg: 19.90039339016934
  pictogram:
    task: hand-over
    size: 0.05864110641179963
    facing_deg: 190.72768920242436
    height: null
    tilt_deg: 17.739926465058748
- id: o7
  type: plate
  at:
  - 0.43823319381763626
  - -0.11311672749621016
  yaw_deg: 6.855483176019405
  pictogram:
    task: eat
    size: 0.06626767278872792
    facing_deg: 192.58185212723987
    height: null
    tilt_deg: 16.520635138605442
