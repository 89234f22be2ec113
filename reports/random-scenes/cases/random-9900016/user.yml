table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:grass.png
      crop: null
  repeat:
  - 9.315330664935697
  - 13.45547762712934
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: skimage:gravel.png
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: stripes
      base:
      - 29
      - 40
      - 130
      accent:
      - 106
      - 84
      - 97
      text: null
      seed: 6536838216291015337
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
  ambient: 0.40016587731003356
  diffuse: 0.6993749503188239
  direction:
  - 0.7348963698224502
  - 0.21383948982652723
  - -1.0
  gain: 0.8155451819118645
objects:
- id: o0
  type: lamp
  at:
  - 0.7457893582122528
  - 0.028322027876494717
  yaw_deg: 4.8377646189039325
  pictogram: null
- id: o1
  type: mug-blue
  at:
  - 0.570334130025704
  - -0.35598923185824877
  yaw_deg: -10.821451702704508
  pictogram: null
- id: o2
  type: mug-white
  at:
  - 0.6877816571958468
  - 0.31905298804041726
  yaw_deg: 3.8826691796998674
  pictogram:
    task: place
    size: 0.058551755009299745
    facing_deg: 183.48305271158165
    height: null
    tilt_deg: 17.11542885825807
- id: o3
  type: hairbrush
  at:
  - 0.4853320699786264
  - 0.06565855104480951
  yaw_deg: 9.76356140064594
  pictogram:
    task: pick
    size: 0.046943115663598725
    facing_deg: 145.78778068547643
    height: null
    tilt_deg: 2.0053874696447282
