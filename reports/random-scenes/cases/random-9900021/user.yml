table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: stripes
      base:
      - 237
      - 43
      - 24
      accent:
      - 234
      - 185
      - 178
      text: null
      seed: 4762994353458201178
  repeat:
  - 4.352741250345053
  - 6.287292917165077
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: skimage:chelsea.png
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 86
      - 147
      - 66
      accent:
      - 111
      - 208
      - 105
      text: null
      seed: 6155621787723749568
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
  ambient: 0.3885765485069757
  diffuse: 0.5488276338924876
  direction:
  - 0.28837604532096117
  - -0.16901443005894445
  - -1.0
  gain: 1.2855355827890653
objects:
- id: o0
  type: book
  at:
  - 0.8194191198299067
  - -0.326960384514201
  yaw_deg: -16.287823911060137
  pictogram:
    task: place
    size: 0.04747702424677861
    facing_deg: 164.0202176478111
    height: null
    tilt_deg: 9.746148255813676
- id: o1
  type: hairbrush
  at:
  - 0.8784814464470574
  - -0.10634123820788491
  yaw_deg: 17.7530481474474
  pictogram:
    task: scratch
    size: 0.04944691680553721
    facing_deg: 151.72901067996202
    height: null
    tilt_deg: 4.774427359719544
- id: o2
  type: tea-box
  at:
  - 0.44617818596120107
  - 0.25634735196387004
  yaw_deg: -23.314291409028726
  pictogram:
    task: hand-over
    size: 0.04194779757986708
    facing_deg: 163.13956598224593
    height: null
    tilt_deg: 7.788862672346442
- id: o3
  type: plate
  at:
  - 0.4107655682932704
  - -0.15092562392743192
  yaw_deg: 7.152417176595016
  pictogram:
    task: eat
    size: 0.059587884571823936
    facing_deg: 200.40312635266395
    height: null
    tilt_deg: 6.139584079647893
- id: o4
  type: plate
  at:
  - 0.7838043831860269
  - 0.04461450370493889
  yaw_deg: -9.982386931340987
  pictogram:
    task: place
    size: 0.06621981312285395
    facing_deg: 211.08950107761126
    height: null
    tilt_deg: 14.074203259386401
- id: o5
  type: bottle-water
  at:
  - 0.7596181092785333
  - 0.35507254913434405
  yaw_deg: -9.802259104457676
  pictogram: null
