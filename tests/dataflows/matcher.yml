# Test dataflow: the real matcher operator, loaded by dora's runtime, on
# opencv-doc's box / box_in_scene, against a scripted robot camera and
# gaze cursor (tests/src/bin/matcher_driver.rs). Run by tests/operators.rs.
strict_types: true
nodes:
  - id: driver
    path: ../../target/release/eyerac-test-matcher-driver
    inputs:
      tick: dora/timer/millis/100
      match_result: { source: matcher/matcher/match_result, queue_policy: backpressure }
    input_types:
      match_result: eyerac/v1/MatchResult
    outputs: [color, detections, selection]
    output_types:
      color: eyerac/v1/Image
      detections: eyerac/v1/Detections
      selection: eyerac/v1/Selection

  - id: matcher
    # box.png is a photograph with no pictogram card around which colours
    # could be checked: surround check off. Confirmation on 2 of 3 frames,
    # so the settings' path is exercised.
    env:
      MATCH_SURROUND_MAX: "0"
      MATCH_CONFIRM_K: "2"
      MATCH_CONFIRM_N: "3"
    operators:
      - id: matcher
        shared-library: ../../target/release/eyerac_matcher
        inputs:
          selection: { source: driver/selection, queue_policy: backpressure }
          color: { source: driver/color, queue_size: 2, queue_policy: drop_oldest }
          detections: { source: driver/detections, queue_size: 2, queue_policy: drop_oldest }
          tick: dora/timer/millis/100
        input_types:
          selection: eyerac/v1/Selection
          color: eyerac/v1/Image
          detections: eyerac/v1/Detections
        outputs: [match_result]
        output_types:
          match_result: eyerac/v1/MatchResult
