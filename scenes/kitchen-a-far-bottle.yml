# SU1's table (scenes/kitchen-a.yml) with the bottle moved toward its far end,
# beyond the arm's reach where dataflow.embedded.yml places the OpenArm:
# its pick card must be refused as unreachable (scenarios/arm-reach.yml).
# Robot base frame: x forward, y left, z up; the table top is z = 0.
table:
  size: [0.90, 1.30]
  centre: [0.62, 0.0]
  texture: { photo: { file: "skimage:coffee.png", crop: [480, 0, 120, 110] } }
  repeat: [8, 12]
room:
  wall_x: 1.45
  floor_z: -0.74
  wall: { photo: { file: "skimage:brick.png" } }
  wall_repeat: [80, 40]
  floor: { pattern: { kind: speckle, base: [90, 80, 70], accent: [150, 140, 120], seed: 21 } }
  floor_repeat: [120, 120]
  posters:
    - { texture: { photo: { file: "opencv:graf1.png" } }, centre: [0.25, 0.45], size: [0.50, 0.40] }
lighting: { ambient: 0.55, diffuse: 0.55, direction: [0.35, -0.25, -1.0], gain: 1.0 }
objects:
  - { id: cup-1, type: cup-red, at: [0.56, 0.16], pictogram: { task: drink, facing_deg: 190 } }
  - { id: fork-1, type: fork, at: [0.52, -0.04], yaw_deg: 8, pictogram: { task: place, facing_deg: 180, tilt_deg: 15 } }
  - { id: bottle-1, type: bottle-water, at: [0.86, -0.28], pictogram: { task: pick, facing_deg: 172, height: 0.10 } }
  - { id: plate-1, type: plate, at: [0.82, 0.04] }
  - { id: book-1, type: book, at: [0.98, 0.34], yaw_deg: 5 }
  - { id: apple-1, type: apple, at: [0.84, -0.38] }
