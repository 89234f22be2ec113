# generated from seed 9500013
name: random-9500013
description: generated from seed 9500013
seed: 9500013
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - -0.0382492001059437
    - -0.33894402133749857
    - 0.4018051967473318
    look_at:
    - 0.6131747445914351
    - -0.016029436502303096
    - 0.02
    sway_deg: 1.0
    sway_hz: 0.3
  camera: pupil-core-world-1280x720
robot:
  scene: user.yml
  pictograms: true
  camera: d455-640x480
  arm:
    camera_look_at:
      eye:
      - 0.12676504377614484
      - -0.13954267023319647
      - 0.4734618817586357
      target:
      - 0.6158786981767836
      - -0.05101227101928189
      - 0.0
  hand_eye:
    translation:
    - 0.0
    - 0.032
    - 0.058
    rpy_deg:
    - 0.0
    - 0.0
    - -90.0
gaze:
  bias_deg: 0.55
  jitter_deg: 0.1
  confidence: 0.95
  looks:
  - target: pictogram:o3
    hold_s: 2.0
  - target: away
    hold_s: 0.6
  looped: true
selections: 20
