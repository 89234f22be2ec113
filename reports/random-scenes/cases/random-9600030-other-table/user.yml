table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:gravel.png
      crop: null
  repeat:
  - 8.111069944975247
  - 11.715989920519801
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 206
      - 38
      - 221
      accent:
      - 184
      - 124
      - 61
      text: null
      seed: 6419231935174896119
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 48
      - 174
      - 162
      accent:
      - 157
      - 87
      - 112
      text: null
      seed: 18319731014945843981
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:starry_night.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.5468735899619799
  diffuse: 0.34686671953223847
  direction:
  - -0.15633816450318494
  - 0.36234992598477445
  - -1.0
  gain: 1.0254148597428214
objects:
- id: o0
  type: plate
  at:
  - 0.7489873871869871
  - 0.2883030432837523
  yaw_deg: -6.1713265842452785
  pictogram:
    task: place
    size: 0.042408749361558654
    facing_deg: 195.48247096578666
    height: null
    tilt_deg: 7.583776472864789
- id: o1
  type: mug-white
  at:
  - 0.8330347086238421
  - -0.0385854007605829
  yaw_deg: 6.017540849413436
  pictogram: null
- id: o2
  type: bottle-juice
  at:
  - 0.5837782382815001
  - 0.07712716983899358
  yaw_deg: 4.052912895988328
  pictogram: null
- id: o3
  type: lamp
  at:
  - 0.5063289086397313
  - 0.25154684212675804
  yaw_deg: -27.744792753032655
  pictogram:
    task: switch-light
    size: 0.04150954711724008
    facing_deg: 187.42965782811893
    height: null
    tilt_deg: 5.026724555029696
- id: o4
  type: apple
  at:
  - 0.36483661625686814
  - -0.05323466464797937
  yaw_deg: -23.884285520605207
  pictogram: null
- id: o5
  type: lamp
  at:
  - 0.5790769414184302
  - -0.10921265834040171
  yaw_deg: -27.61955860021053
  pictogram:
    task: switch-light
    size: 0.046420398514777625
    facing_deg: 191.4701116139322
    height: null
    tilt_deg: 13.050722487269152
- id: o6
  type: mug-blue
  at:
  - 0.8902908934389828
  - 0.12238989833829415
  yaw_deg: 3.0079425298419267
  pictogram:
    task: pick
    size: 0.04626615299986078
    facing_deg: 201.24324884243816
    height: null
    tilt_deg: 1.2062660366421074
- id: o7
  type: apple
  at:
  - 0.5628174022443878
  - -0.42748243796621116
  yaw_deg: -29.916658011275864
  pictogram: null
