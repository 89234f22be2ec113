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
      - 56
      - 214
      - 132
      accent:
      - 161
      - 209
      - 90
      text: null
      seed: 985164727532547737
  repeat:
  - 3.315180146558646
  - 4.788593545029156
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
      kind: checks
      base:
      - 162
      - 131
      - 244
      accent:
      - 49
      - 242
      - 246
      text: null
      seed: 2219039794181660559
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
  ambient: 0.33525888399350656
  diffuse: 0.47788630904795487
  direction:
  - -0.7778673775033245
  - 0.2137985814978436
  - -1.0
  gain: 0.6323626000002506
objects:
- id: o0
  type: plate
  at:
  - 0.6700432899245344
  - -0.2765881873734516
  yaw_deg: -11.79363302771117
  pictogram: null
- id: o1
  type: cup-red
  at:
  - 0.41941914846934725
  - -0.16179610077031997
  yaw_deg: 20.458287577882203
  pictogram:
    task: place
    size: 0.05557218818063761
    facing_deg: 153.29663006588834
    height: null
    tilt_deg: 7.1125813572694385
- id: o2
  type: cup-red
  at:
  - 0.5126500087507999
  - 0.1290146634241421
  yaw_deg: 23.627315460180235
  pictogram: null
- id: o3
  type: lamp
  at:
  - 0.5020180218380759
  - -0.3811260073949824
  yaw_deg: 27.282260939485013
  pictogram:
    task: switch-light
    size: 0.062310084067954935
    facing_deg: 167.3637370122517
    height: null
    tilt_deg: 2.6617196889748396
- id: o4
  type: apple
  at:
  - 0.813678283154944
  - 0.2196265260850052
  yaw_deg: 5.707264672713393
  pictogram: null
- id: o5
  type: mug-blue
  at:
  - 0.37951536706335387
  - 0.4139979254293952
  yaw_deg: -11.477490715459034
  pictogram:
    task: pick
    size: 0.05426623477149853
    facing_deg: 158.5114278978933
    height: null
    tilt_deg: 3.345691227888432
- id: o6
  type: tea-box
  at:
  - 0.581353657007433
  - -0.09011108316564163
  yaw_deg: -8.314486574949456
  pictogram: null
- id: o7
  type: mug-blue
  at:
  - 0.8455150512232488
  - -0.031848714446524706
  yaw_deg: -12.026602485039799
  pictogram:
    task: drink
    size: 0.06564363526578726
    facing_deg: 196.33128409779874
    height: null
    tilt_deg: 5.050126698906681
