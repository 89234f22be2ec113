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
      - 59
      - 215
      - 31
      accent:
      - 76
      - 20
      - 63
      text: null
      seed: 7433196036862918841
  repeat:
  - 6.968775150899257
  - 10.066008551298927
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:messi5.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 247
      - 154
      - 227
      accent:
      - 76
      - 137
      - 117
      text: null
      seed: 18243286597021002019
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:starry_night.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.6272114410650143
  diffuse: 0.3153821462083045
  direction:
  - -0.12664334985860282
  - 0.402317210347072
  - -1.0
  gain: 0.714234028583886
objects:
- id: o0
  type: mug-white
  at:
  - 0.4947650521624816
  - 0.1829466956355292
  yaw_deg: -12.216565250406521
  pictogram: null
- id: o1
  type: bottle-juice
  at:
  - 0.6782241831048393
  - -0.0448594564223849
  yaw_deg: -16.442076597755833
  pictogram:
    task: place
    size: 0.055659318601667125
    facing_deg: 181.2519026743156
    height: null
    tilt_deg: 9.18717736952357
- id: o2
  type: apple
  at:
  - 0.4940124672335857
  - -0.2669872195067905
  yaw_deg: 2.6570741871160166
  pictogram: null
- id: o3
  type: mug-blue
  at:
  - 0.7245658404675904
  - 0.14276569674128856
  yaw_deg: 15.649246505413203
  pictogram:
    task: place
    size: 0.05165060949503536
    facing_deg: 209.8024314443049
    height: null
    tilt_deg: 6.358332738345944
- id: o4
  type: lamp
  at:
  - 0.4051192543537372
  - 0.38470003313831713
  yaw_deg: 4.835236608409403
  pictogram:
    task: switch-light
    size: 0.06214366638674763
    facing_deg: 152.136006438156
    height: null
    tilt_deg: 9.642442088759108
- id: o5
  type: book
  at:
  - 0.6782338507152549
  - 0.3245685018067815
  yaw_deg: -27.080980867552476
  pictogram:
    task: place
    size: 0.05240150708195823
    facing_deg: 198.59154021741494
    height: null
    tilt_deg: 12.548265483420465
- id: o6
  type: hairbrush
  at:
  - 0.8533601103082269
  - -0.12443612789139653
  yaw_deg: 7.683443424498961
  pictogram: null
- id: o7
  type: mug-white
  at:
  - 0.33791194834554
  - -0.42570617132536426
  yaw_deg: 10.19413087472099
  pictogram:
    task: hand-over
    size: 0.06306347768794335
    facing_deg: 184.85812895115163
    height: null
    tilt_deg: 16.839858717713653
