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
  - 6.373437498877966
  - 9.206076387268173
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:starry_night.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: checks
      base:
      - 147
      - 29
      - 193
      accent:
      - 130
      - 36
      - 74
      text: null
      seed: 1022069418745780967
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
  ambient: 0.4731090039438329
  diffuse: 0.3932426474088026
  direction:
  - -0.3708535341029041
  - 0.3997375002815733
  - -1.0
  gain: 1.274061285727575
objects:
- id: o0
  type: apple
  at:
  - 0.8580929995611628
  - -0.02314654565880705
  yaw_deg: 27.106623946782882
  pictogram:
    task: pick
    size: 0.06834134051775545
    facing_deg: 173.9883402859673
    height: null
    tilt_deg: 13.830852481382824
- id: o1
  type: tea-box
  at:
  - 0.769220049560289
  - -0.1933128524565346
  yaw_deg: 6.400380480289783
  pictogram:
    task: fill-cup
    size: 0.057799426842269436
    facing_deg: 213.1291898318056
    height: null
    tilt_deg: 3.3077483840230704
- id: o2
  type: apple
  at:
  - 0.40937513635308265
  - 0.2877386693644076
  yaw_deg: 3.0790672975751505
  pictogram:
    task: stop
    size: 0.05434570374895155
    facing_deg: 192.87069295225146
    height: null
    tilt_deg: 17.577785808463933
- id: o3
  type: mug-white
  at:
  - 0.7724337473145723
  - 0.3293460169080398
  yaw_deg: -14.844125684768557
  pictogram:
    task: brush
    size: 0.04001832220729258
    facing_deg: 159.02712502339168
    height: null
    tilt_deg: 5.176160928047908
- id: o4
  type: book
  at:
  - 0.38072336869939566
  - -0.11102125902840383
  yaw_deg: -17.175688870805526
  pictogram:
    task: stop
    size: 0.0683275270904343
    facing_deg: 175.90726614599103
    height: null
    tilt_deg: 7.208658140838042
- id: o5
  type: book
  at:
  - 0.6865149351890371
  - 0.09794872462182883
  yaw_deg: -7.52837251325985
  pictogram:
    task: eat
    size: 0.0411860911263255
    facing_deg: 156.3322199150806
    height: null
    tilt_deg: 13.935704728729355
