# Object library: the object detector's classes (class id = position) and
# the object types scenes place. Colours are RGB. Photographs are real
# (`opencv:` Debian's opencv-doc, `skimage:` the scikit-image wheel's data,
# both installed by scripts/setup); patterns are made by the project from
# the seed given here. Licences: coffee.png and brick.png CC0
# (scikit-image docs), page.png part of scikit-image's BSD-3-Clause data,
# opencv-doc images under OpenCV's licence (Debian copyright file).
classes: [bottle, cup, fork, spoon, plate, brush, lamp, box, book, apple]
types:
  cup-red:
    class: cup
    shape: { cylinder: { radius: 0.040, height: 0.090 } }
    side: { photo: { file: "skimage:coffee.png", crop: [190, 200, 200, 60] } }
    top: { photo: { file: "skimage:coffee.png", crop: [230, 110, 120, 70] } }
    source: scikit-image coffee.png (the cup's glaze and the coffee)
  mug-blue:
    class: cup
    shape: { cylinder: { radius: 0.042, height: 0.100 } }
    side: { pattern: { kind: label, base: [30, 70, 160], accent: [235, 235, 240], text: "MORNING", seed: 11 } }
    top: { solid: [70, 40, 25] }
  mug-white:
    class: cup
    shape: { cylinder: { radius: 0.041, height: 0.095 } }
    side: { pattern: { kind: speckle, base: [240, 240, 236], accent: [40, 120, 60], seed: 12 } }
    top: { solid: [200, 200, 205] }
  bottle-water:
    class: bottle
    shape: { cylinder: { radius: 0.034, height: 0.240 } }
    side: { pattern: { kind: label, base: [20, 90, 190], accent: [245, 250, 255], text: "AQUA", seed: 3 } }
    top: { solid: [230, 230, 235] }
  bottle-juice:
    class: bottle
    shape: { cylinder: { radius: 0.036, height: 0.220 } }
    side: { photo: { file: "opencv:orange.jpg" } }
    top: { solid: [250, 140, 20] }
    source: opencv-doc orange.jpg
  fork:
    class: fork
    shape: { box: { size: [0.190, 0.026, 0.008] } }
    side: { pattern: { kind: metal, base: [150, 150, 158], accent: [225, 225, 232], seed: 5 } }
    top: { pattern: { kind: metal, base: [150, 150, 158], accent: [225, 225, 232], seed: 6 } }
  spoon:
    class: spoon
    shape: { box: { size: [0.170, 0.035, 0.008] } }
    side: { pattern: { kind: metal, base: [160, 158, 150], accent: [230, 228, 220], seed: 7 } }
    top: { pattern: { kind: metal, base: [160, 158, 150], accent: [230, 228, 220], seed: 8 } }
  plate:
    class: plate
    shape: { cylinder: { radius: 0.110, height: 0.020 } }
    side: { pattern: { kind: stripes, base: [245, 245, 240], accent: [40, 60, 140], seed: 9 } }
    top: { pattern: { kind: checks, base: [248, 248, 244], accent: [200, 60, 50], seed: 10 } }
  hairbrush:
    class: brush
    shape: { box: { size: [0.050, 0.060, 0.200] } }
    side: { pattern: { kind: label, base: [120, 30, 110], accent: [250, 220, 60], text: "BRUSH", seed: 13 } }
    top: { solid: [40, 30, 30] }
  lamp:
    class: lamp
    shape: { cylinder: { radius: 0.060, height: 0.280 } }
    side: { pattern: { kind: stripes, base: [250, 235, 190], accent: [90, 70, 40], seed: 14 } }
    top: { solid: [255, 250, 220] }
  tea-box:
    class: box
    shape: { box: { size: [0.070, 0.110, 0.160] } }
    side: { photo: { file: "opencv:box.png" } }
    top: { photo: { file: "opencv:box.png", crop: [60, 20, 200, 80] } }
    source: opencv-doc box.png (the same box as box_in_scene.png)
  book:
    class: book
    shape: { box: { size: [0.160, 0.030, 0.230] } }
    side: { photo: { file: "skimage:page.png" } }
    top: { solid: [230, 225, 210] }
    source: scikit-image page.png
  apple:
    class: apple
    shape: { cylinder: { radius: 0.040, height: 0.075 } }
    side: { photo: { file: "opencv:apple.jpg", crop: [60, 60, 280, 200] } }
    top: { photo: { file: "opencv:apple.jpg", crop: [120, 40, 140, 100] } }
    source: opencv-doc apple.jpg
