table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: wood
      base:
      - 41
      - 54
      - 128
      accent:
      - 215
      - 161
      - 157
      text: null
      seed: 9957641962467675420
  repeat:
  - 9.888137150272328
  - 14.282864772615586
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
      - 145
      - 204
      - 167
      accent:
      - 81
      - 152
      - 169
      text: null
      seed: 2250683045784244509
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:HappyFish.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.5837701515520074
  diffuse: 0.4582511585109949
  direction:
  - -0.3854947395199645
  - 0.2890065524280536
  - -1.0
  gain: 0.4917379826594507
objects:
- id: o0
  type: mug-white
  at:
  - 0.6871932227621421
  - 0.37875658856697236
  yaw_deg: -21.18884818938583
  pictogram:
    task: place
    size: 0.06285584252746669
    facing_deg: 189.5019998579537
    height: null
    tilt_deg: 18.90581203008219
- id: o1
  type: mug-blue
  at:
  - 0.3398284888801399
  - -0.03978737183755019
  yaw_deg: -22.534897564274235
  pictogram:
    task: hand-over
    size: 0.04322530940414509
    facing_deg: 186.5545302578816
    height: null
    tilt_deg: 13.105592030660844
- id: o2
  type: fork
  at:
  - 0.4908650690485433
  - -0.23281092446271945
  yaw_deg: -20.70147071073422
  pictogram: null
- id: o3
  type: plate
  at:
  - 0.8467498580278222
  - -0.07372379000603049
  yaw_deg: 21.495892534583597
  pictogram:
    task: eat
    size: 0.06748867103736114
    facing_deg: 172.44436078416922
    height: null
    tilt_deg: 17.327011103007624
- id: o4
  type: mug-blue
  at:
  - 0.4004527854504523
  - 0.36672779178952075
  yaw_deg: 18.15251773983735
  pictogram:
    task: place
    size: 0.04852903255588391
    facing_deg: 154.4922425577554
    height: null
    tilt_deg: 8.78542755909979
- id: o5
  type: lamp
  at:
  - 0.6537006037800633
  - -0.44636623447970075
  yaw_deg: -27.014871794259207
  pictogram:
    task: switch-light
    size: 0.042287143992091956
    facing_deg: 164.8902526305753
    height: null
    tilt_deg: 2.3932074625385935
