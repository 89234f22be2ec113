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
  - 4.512990897774319
  - 6.518764630118461
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:messi5.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: wood
      base:
      - 155
      - 130
      - 45
      accent:
      - 142
      - 178
      - 189
      text: null
      seed: 2356745917513238591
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
  ambient: 0.28903839820691685
  diffuse: 0.7236539373250401
  direction:
  - -0.6216294950779417
  - -0.5646527049378012
  - -1.0
  gain: 0.6181458796724894
objects:
- id: o0
  type: hairbrush
  at:
  - 0.6447042387609624
  - -0.4252391315807207
  yaw_deg: -6.586247525335089
  pictogram: null
- id: o1
  type: book
  at:
  - 0.8273599991759831
  - 0.09132151475877537
  yaw_deg: 23.15103382936889
  pictogram:
    task: place
    size: 0.04785107878956398
    facing_deg: 185.26427480495335
    height: null
    tilt_deg: 19.255592145516758
- id: o2
  type: lamp
  at:
  - 0.44975123957043667
  - -0.4325990786430571
  yaw_deg: 10.330749815443141
  pictogram:
    task: switch-light
    size: 0.04703563827715657
    facing_deg: 182.1110707640286
    height: null
    tilt_deg: 13.28981534653174
- id: o3
  type: plate
  at:
  - 0.8966447520085064
  - -0.23699184586533933
  yaw_deg: -29.322930537372525
  pictogram:
    task: place
    size: 0.06423043830084194
    facing_deg: 183.0108193932703
    height: null
    tilt_deg: 3.411422086764686
- id: o4
  type: mug-white
  at:
  - 0.5511517233056495
  - 0.3003015384421672
  yaw_deg: 3.3308203410598054
  pictogram:
    task: hand-over
    size: 0.04015571915247959
    facing_deg: 187.85677518954364
    height: null
    tilt_deg: 9.784110591347002
