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
      - 227
      - 179
      - 162
      accent:
      - 52
      - 240
      - 129
      text: null
      seed: 8709739412394996092
  repeat:
  - 6.017836964795192
  - 8.692431171370833
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 177
      - 86
      - 28
      accent:
      - 113
      - 247
      - 173
      text: null
      seed: 12056194784643232399
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: speckle
      base:
      - 162
      - 190
      - 242
      accent:
      - 187
      - 245
      - 240
      text: null
      seed: 16392798232671621858
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: skimage:gravel.png
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.37296798231796896
  diffuse: 0.6772573474009335
  direction:
  - 0.7402300425537178
  - 0.39871855628890573
  - -1.0
  gain: 0.7893388955226173
objects:
- id: o0
  type: apple
  at:
  - 0.7251013922568387
  - 0.1204613850937598
  yaw_deg: -19.39266840273281
  pictogram: null
- id: o1
  type: bottle-juice
  at:
  - 0.5211404683747451
  - -0.07945792121457274
  yaw_deg: 16.022319647486782
  pictogram:
    task: place
    size: 0.04996855278715259
    facing_deg: 155.27156948495056
    height: null
    tilt_deg: 19.522251755411695
- id: o2
  type: mug-white
  at:
  - 0.9009097361645253
  - -0.16614043304974438
  yaw_deg: 0.7307290773663837
  pictogram:
    task: pick
    size: 0.05833238008574725
    facing_deg: 213.461673860475
    height: null
    tilt_deg: 5.061054727879348
- id: o3
  type: book
  at:
  - 0.3508424856961744
  - -0.23036960084041788
  yaw_deg: -13.91402154851949
  pictogram:
    task: place
    size: 0.0582901654373989
    facing_deg: 183.93746699353215
    height: null
    tilt_deg: 12.636801876885656
- id: o4
  type: mug-white
  at:
  - 0.49239756032662046
  - 0.2632282703507815
  yaw_deg: 4.759213921338883
  pictogram:
    task: hand-over
    size: 0.06593398563520332
    facing_deg: 160.04319886238977
    height: null
    tilt_deg: 14.479425515671934
- id: o5
  type: cup-red
  at:
  - 0.633768320213519
  - 0.41705906966407014
  yaw_deg: 9.465320039246308
  pictogram:
    task: pick
    size: 0.0691131247838481
    facing_deg: 146.32537481542363
    height: null
    tilt_deg: 3.2056370467278272
- id: o6
  type: book
  at:
  - 0.8104819653376961
  - -0.36365007860381726
  yaw_deg: -20.173363983804546
  pictogram:
    task: pick
    size: 0.06530697581364608
    facing_deg: 164.87109516612136
    height: null
    tilt_deg: 4.188202792451223
