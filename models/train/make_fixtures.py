"""Writes the detector's test models (tests/fixtures/*.onnx): tiny ONNX
graphs with Ultralytics' metadata and a head output fixed in advance, so the
Rust decoding is checked against known boxes. Needs the `onnx` package (the
training environment has it); the fixtures are committed.

    .deps/train/bin/python models/train/make_fixtures.py
"""
import os
import onnx
from onnx import TensorProto, helper
import numpy as np
import yaml
import ultralytics

OUT = os.path.join(os.path.dirname(__file__), "..", "..", "tests", "fixtures")


def model(path, names, candidates, size):
    nc = len(names)
    head = np.zeros((1, 4 + nc, len(candidates)), dtype=np.float32)
    for i, (cx, cy, w, h, cls, score) in enumerate(candidates):
        head[0, 0:4, i] = [cx, cy, w, h]
        head[0, 4 + cls, i] = score
    const = helper.make_tensor("head", TensorProto.FLOAT, head.shape, head.flatten().tolist())
    zero = helper.make_tensor("zero", TensorProto.FLOAT, [], [0.0])
    nodes = [
        # output = head + 0·mean(images): depends on the input, always the same.
        helper.make_node("ReduceMean", ["images"], ["m"], keepdims=0),
        helper.make_node("Mul", ["m", "zero"], ["z"]),
        helper.make_node("Add", ["head", "z"], ["output0"]),
    ]
    graph = helper.make_graph(
        nodes,
        "fixture",
        [helper.make_tensor_value_info("images", TensorProto.FLOAT, [1, 3, size, size])],
        [helper.make_tensor_value_info("output0", TensorProto.FLOAT, list(head.shape))],
        initializer=[const, zero],
    )
    m = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 13)])
    m.ir_version = 8
    meta = {
        "description": "EyeRAC test fixture",
        "author": "EyeRAC",
        "version": "fixture-1",
        "stride": "32",
        "task": "detect",
        "imgsz": f"[{size}, {size}]",
        "names": "{" + ", ".join(f"{i}: '{n}'" for i, n in enumerate(names)) + "}",
    }
    for k, v in meta.items():
        p = m.metadata_props.add()
        p.key, p.value = k, v
    onnx.checker.check_model(m)
    onnx.save(m, path)


os.makedirs(OUT, exist_ok=True)
# 64×64 input; boxes in input pixels (cx, cy, w, h, class, score).
model(
    os.path.join(OUT, "yolo-known-output.onnx"),
    ["drink", "eat", "stop"],
    [
        (20, 30, 10, 10, 0, 0.90),  # kept
        (21, 30, 10, 10, 0, 0.80),  # same class, IoU 0.82 with the first: suppressed
        (21, 30, 10, 10, 1, 0.70),  # other class, same place: kept (class-aware)
        (50, 40, 8, 8, 2, 0.30),    # under the 0.5 threshold
        (45, 25, 6, 6, 0, 0.60),    # kept
        (10, 4, 4, 4, 1, 0.95),     # inside the letterbox padding of a 3:2 image: dropped
    ],
    64,
)
coco = yaml.safe_load(open(os.path.join(os.path.dirname(ultralytics.__file__), "cfg", "datasets", "coco.yaml")))["names"]
model(
    os.path.join(OUT, "yolo-coco80.onnx"),
    [coco[i] for i in range(80)],
    [(32, 32, 20, 30, 0, 0.9), (10, 40, 6, 6, 79, 0.8)],
    64,
)
print("fixtures written to", os.path.abspath(OUT))
