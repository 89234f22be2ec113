table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:starry_night.jpg
      crop: null
  repeat:
  - 7.006156781524513
  - 10.120004239979853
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
      kind: speckle
      base:
      - 137
      - 193
      - 23
      accent:
      - 174
      - 138
      - 51
      text: null
      seed: 9234467354640988114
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
  ambient: 0.5612009407571953
  diffuse: 0.47322629357197604
  direction:
  - -0.49674566118348873
  - 0.5860483293614369
  - -1.0
  gain: 0.8881747594593514
objects:
- id: o0
  type: mug-white
  at:
  - 0.8614467243199148
  - -0.23059310303771474
  yaw_deg: 6.113175473470221
  pictogram: null
- id: o1
  type: fork
  at:
  - 0.4660480865496468
  - 0.4233878255642779
  yaw_deg: -28.300878053955
  pictogram:
    task: place
    size: 0.06317518241492479
    facing_deg: 214.48827308378316
    height: null
    tilt_deg: 18.499572775599717
- id: o2
  type: bottle-water
  at:
  - 0.7458939473240613
  - 0.30885974032149144
  yaw_deg: 19.6389721478941
  pictogram: null
- id: o3
  type: plate
  at:
  - 0.46726853713352084
  - -0.16448544659607692
  yaw_deg: -29.568575653649035
  pictogram: null
- id: o4
  type: tea-box
  at:
  - 0.3561908792549559
  - -0.3085473164357904
  yaw_deg: -11.407314086036742
  pictogram: null
- id: o5
  type: mug-blue
  at:
  - 0.3876458966941031
  - 0.20605630154490637
  yaw_deg: 25.781838333092992
  pictogram: null
- id: o6
  type: tea-box
  at:
  - 0.7881132700558825
  - 0.08350720961294567
  yaw_deg: 18.001517780668472
  pictogram:
    task: place
    size: 0.04706815251363683
    facing_deg: 196.36373554036274
    height: null
    tilt_deg: 16.150845611945158
