# Test dataflow: the YOLO operator with a model file that does not exist:
# it names the file at start and stays up answering nothing (a restart
# policy must not make it crash-loop). Run by tests/operators.rs.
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
    env:
      YOLO_MODEL: ../fixtures/does-not-exist.onnx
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
