table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:chelsea.png
      crop: null
  repeat:
  - 2.6170170016401837
  - 3.780135669035821
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: stripes
      base:
      - 193
      - 233
      - 193
      accent:
      - 242
      - 109
      - 48
      text: null
      seed: 16725383000371326349
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 57
      - 246
      - 157
      accent:
      - 52
      - 151
      - 40
      text: null
      seed: 15260444354383615012
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:butterfly.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.33166242253735406
  diffuse: 0.38412732295557894
  direction:
  - 0.3721992337387139
  - -0.33587359580419796
  - -1.0
  gain: 0.8359852966241547
objects:
- id: o0
  type: book
  at:
  - 0.4249397533783684
  - -0.0156103582431383
  yaw_deg: -13.472835417405022
  pictogram: null
- id: o1
  type: bottle-water
  at:
  - 0.7309555512631289
  - -0.3154198337703069
  yaw_deg: -0.8353741563203627
  pictogram:
    task: brush
    size: 0.04146674686556478
    facing_deg: 208.4774142955876
    height: null
    tilt_deg: 7.606216123102523
- id: o2
  type: fork
  at:
  - 0.854849386074221
  - 0.40182836552026946
  yaw_deg: 19.21482087436121
  pictogram:
    task: brush
    size: 0.06862500484171646
    facing_deg: 166.3457010017721
    height: null
    tilt_deg: 15.826159043115942
- id: o3
  type: book
  at:
  - 0.3686666822775631
  - 0.3297441574200824
  yaw_deg: -5.769549658724571
  pictogram:
    task: drink
    size: 0.0654665925587806
    facing_deg: 204.6592869151165
    height: null
    tilt_deg: 3.9724818235979686
- id: o4
  type: mug-blue
  at:
  - 0.7202154510931352
  - 0.262726757850228
  yaw_deg: 0.837445908087382
  pictogram:
    task: brush
    size: 0.04866616532306562
    facing_deg: 187.56058776042917
    height: null
    tilt_deg: 8.664005659945794
