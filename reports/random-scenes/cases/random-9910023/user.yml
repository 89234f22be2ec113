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
      - 157
      - 186
      - 79
      accent:
      - 153
      - 134
      - 42
      text: null
      seed: 5088621313557493882
  repeat:
  - 6.297520768161256
  - 9.096418887344036
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:starry_night.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 31
      - 150
      - 41
      accent:
      - 182
      - 44
      - 128
      text: null
      seed: 12997268240183920709
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:blox.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.3460738811688698
  diffuse: 0.48798822399994196
  direction:
  - -0.36595250021549824
  - 0.221889263001674
  - -1.0
  gain: 1.1051725882665897
objects:
- id: o0
  type: bottle-juice
  at:
  - 0.41750504093539187
  - -0.09012038549952868
  yaw_deg: 14.060460244166933
  pictogram: null
- id: o1
  type: hairbrush
  at:
  - 0.6617040340231225
  - 0.10025579454833214
  yaw_deg: 5.011027920627093
  pictogram: null
- id: o2
  type: hairbrush
  at:
  - 0.39522055833332836
  - 0.11647974941781954
  yaw_deg: 11.339519819341824
  pictogram:
    task: place
    size: 0.055399549773316875
    facing_deg: 148.24160699323147
    height: null
    tilt_deg: 16.13957058437045
- id: o3
  type: apple
  at:
  - 0.8887113238197255
  - 0.36007538510939574
  yaw_deg: 29.44715191016214
  pictogram: null
- id: o4
  type: tea-box
  at:
  - 0.8746161890635491
  - 0.03540584607870994
  yaw_deg: 24.45517947413449
  pictogram:
    task: place
    size: 0.04865999858287606
    facing_deg: 176.68251080184734
    height: null
    tilt_deg: 16.06948608089595
- id: o5
  type: bottle-water
  at:
  - 0.40903571639680325
  - -0.42962818617021264
  yaw_deg: -15.606533489447711
  pictogram:
    task: pick
    size: 0.050754363500714
    facing_deg: 197.94054864105743
    height: null
    tilt_deg: 13.583022223556682
- id: o6
  type: bottle-juice
  at:
  - 0.5571152522444175
  - -0.35651159067910654
  yaw_deg: 27.70058002848063
  pictogram:
    task: pick
    size: 0.06028140921963143
    facing_deg: 163.8240151074516
    height: null
    tilt_deg: 14.256912593317036
