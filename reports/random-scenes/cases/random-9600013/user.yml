table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:messi5.jpg
      crop: null
  repeat:
  - 9.362222308638632
  - 13.523210001366913
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 35
      - 97
      - 56
      accent:
      - 61
      - 41
      - 80
      text: null
      seed: 5512165979881854660
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: wood
      base:
      - 153
      - 138
      - 182
      accent:
      - 100
      - 246
      - 155
      text: null
      seed: 8551060383959149099
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:messi5.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.5384997078217838
  diffuse: 0.521502963404318
  direction:
  - 0.45859877025828477
  - -0.7518487023767566
  - -1.0
  gain: 1.034235371949644
objects:
- id: o0
  type: tea-box
  at:
  - 0.5321035733081343
  - 0.0675349738234349
  yaw_deg: -1.2702446021961968
  pictogram: null
- id: o1
  type: tea-box
  at:
  - 0.5067482746612626
  - -0.38344696787967025
  yaw_deg: 25.34956439381724
  pictogram:
    task: hand-over
    size: 0.04088860792313481
    facing_deg: 205.04031089477996
    height: null
    tilt_deg: 1.9286603038749472
- id: o2
  type: bottle-water
  at:
  - 0.745946298492626
  - -0.037837520039070684
  yaw_deg: 19.3582078727363
  pictogram:
    task: place
    size: 0.05535025778007374
    facing_deg: 166.83834015681865
    height: null
    tilt_deg: 8.550715729276682
- id: o3
  type: mug-blue
  at:
  - 0.7538230666198187
  - 0.3128543512656674
  yaw_deg: 18.614116639916368
  pictogram:
    task: pick
    size: 0.050041718361611344
    facing_deg: 152.6621502752977
    height: null
    tilt_deg: 3.728713827077481
- id: o4
  type: book
  at:
  - 0.5647603068426209
  - -0.15187183190041864
  yaw_deg: -12.91963573044275
  pictogram:
    task: hand-over
    size: 0.05139893395941448
    facing_deg: 154.64779165082086
    height: null
    tilt_deg: 4.689671312805341
- id: o5
  type: cup-red
  at:
  - 0.6855648888216685
  - -0.2925022158034411
  yaw_deg: -11.499188531738469
  pictogram:
    task: place
    size: 0.059179292285715196
    facing_deg: 186.11462737840165
    height: null
    tilt_deg: 1.022264234796424
