# kitchen-a with the book moved within the arm's reach and carrying the
# hand-over pictogram (the task added in docs/adding-a-task.md); cup and
# bottle keep theirs, so the user can also pick the wrong card.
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
  - { id: book-1, type: book, at: [0.64, 0.02], yaw_deg: 5, pictogram: { task: hand-over, facing_deg: 180, height: 0.08 } }
  - { id: bottle-1, type: bottle-water, at: [0.66, -0.22], pictogram: { task: pick, facing_deg: 172, height: 0.10 } }
  - { id: plate-1, type: plate, at: [0.82, 0.04] }
  - { id: apple-1, type: apple, at: [0.84, -0.38] }
