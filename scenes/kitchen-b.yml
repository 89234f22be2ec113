# Another table, for the robot in SU3 (the user and the robot see different
# scenes): other cup, bottle and cutlery, other cloth, wall and light. It
# carries the same tasks' pictograms, so only the objects can tell the
# scenes apart.
table:
  size: [0.90, 1.30]
  centre: [0.62, 0.0]
  texture: { pattern: { kind: checks, base: [235, 235, 225], accent: [40, 90, 150], seed: 31 } }
  repeat: [3, 4]
room:
  wall_x: 1.50
  floor_z: -0.74
  wall: { pattern: { kind: stripes, base: [225, 215, 190], accent: [190, 175, 150], seed: 32 } }
  wall_repeat: [40, 20]
  floor: { pattern: { kind: wood, base: [120, 80, 45], accent: [170, 120, 70], seed: 33 } }
  floor_repeat: [40, 40]
  posters:
    - { texture: { photo: { file: "opencv:baboon.jpg" } }, centre: [-0.20, 0.40], size: [0.40, 0.40] }
lighting: { ambient: 0.45, diffuse: 0.65, direction: [-0.30, 0.30, -1.0], gain: 1.05 }
objects:
  - { id: mug-2, type: mug-blue, at: [0.60, 0.10], pictogram: { task: drink, facing_deg: 178 } }
  - { id: spoon-2, type: spoon, at: [0.50, -0.10], yaw_deg: -12, pictogram: { task: place, facing_deg: 185, tilt_deg: 12 } }
  - { id: bottle-2, type: bottle-juice, at: [0.72, -0.26], pictogram: { task: pick, facing_deg: 180, height: 0.10 } }
  - { id: box-2, type: tea-box, at: [0.86, 0.28], yaw_deg: -10 }
  - { id: brush-2, type: hairbrush, at: [0.90, -0.05] }
  - { id: lamp-2, type: lamp, at: [1.05, -0.42] }
