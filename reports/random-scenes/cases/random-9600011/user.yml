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
      - 42
      - 176
      - 178
      accent:
      - 150
      - 118
      - 146
      text: null
      seed: 2843813891237823963
  repeat:
  - 4.669704749171554
  - 6.74512908213669
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: skimage:gravel.png
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 43
      - 191
      - 228
      accent:
      - 235
      - 155
      - 142
      text: null
      seed: 4931692976480306504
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
  ambient: 0.5775102658878468
  diffuse: 0.5672683028381795
  direction:
  - -0.654857498889962
  - -0.21126667833843737
  - -1.0
  gain: 0.7055627870127333
objects:
- id: o0
  type: plate
  at:
  - 0.5239381500808291
  - -0.0012401889833773439
  yaw_deg: -26.66644379043891
  pictogram:
    task: pick
    size: 0.054271391956966834
    facing_deg: 168.9361015856135
    height: null
    tilt_deg: 16.706224167534494
- id: o1
  type: bottle-water
  at:
  - 0.7275154386489019
  - 0.34498091860464924
  yaw_deg: -17.513352267260316
  pictogram:
    task: place
    size: 0.0596730345290825
    facing_deg: 145.11357630838305
    height: null
    tilt_deg: 1.7341303660751661
- id: o2
  type: book
  at:
  - 0.8769324217102621
  - 0.43701455780221893
  yaw_deg: 20.515814506424505
  pictogram: null
- id: o3
  type: mug-white
  at:
  - 0.5143342044334619
  - 0.2689696118474136
  yaw_deg: -27.538854280600958
  pictogram: null
- id: o4
  type: lamp
  at:
  - 0.84437710130104
  - -0.06953145810168597
  yaw_deg: -14.589544796007626
  pictogram:
    task: switch-light
    size: 0.06079488570534945
    facing_deg: 148.3662152160902
    height: null
    tilt_deg: 3.6020607892044865
- id: o5
  type: lamp
  at:
  - 0.5596506043010321
  - -0.4252088289182119
  yaw_deg: 19.40278334098278
  pictogram:
    task: switch-light
    size: 0.04826229813281827
    facing_deg: 211.2466056375802
    height: null
    tilt_deg: 3.9065447289635458
- id: o6
  type: mug-blue
  at:
  - 0.850569330509152
  - 0.1981177282873995
  yaw_deg: 2.3124570486922806
  pictogram:
    task: hand-over
    size: 0.05430391937206661
    facing_deg: 175.66908462093613
    height: null
    tilt_deg: 13.100870475504841
- id: o7
  type: plate
  at:
  - 0.4953985821622373
  - -0.16200122466352354
  yaw_deg: 7.583233113943436
  pictogram:
    task: place
    size: 0.045003870409325304
    facing_deg: 166.75647778681744
    height: null
    tilt_deg: 18.498364116742536
