# Test dataflow: the real YOLO operator, loaded by dora's runtime, on the
# known-output fixture model, against a scripted peer
# (tests/src/bin/yolo_driver.rs). Run by tests/operators.rs.
# YOLO_MODEL comes from the environment (the tests give a fixture model;
# the model-swap test swaps the file it names).
strict_types: true
nodes:
  - id: driver
    path: ../../target/release/eyerac-test-yolo-driver
    inputs:
      tick: dora/timer/millis/50
      detections: yolo/yolo/detections
    input_types:
      detections: eyerac/v1/Detections
    outputs: [image]
    output_types:
      image: eyerac/v1/Image

  - id: yolo
    operators:
      - id: yolo
        shared-library: ../../target/release/eyerac_yolo
        inputs:
          image: { source: driver/image, queue_size: 2, queue_policy: drop_oldest }
        input_types:
          image: eyerac/v1/Image
        outputs: [detections]
        output_types:
          detections: eyerac/v1/Detections
