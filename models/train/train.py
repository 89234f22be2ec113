"""Trains one EyeRAC detector from scratch and exports it to ONNX.

YOLOv12n from Ultralytics' `yolo12n.yaml` (no pretrained weights exist
here), on a data set written by `eyerac-scene export-yolo`. Ultralytics is
AGPL-3.0 and a training-time tool only: the runtime reads the ONNX file.
Run through scripts/train-models, which prepares the environment and data.
"""
import argparse
import json
import os
import shutil
import sys
import time

from ultralytics import YOLO

p = argparse.ArgumentParser()
p.add_argument("--data", required=True)
p.add_argument("--name", required=True, help="pictograms or objects")
p.add_argument("--out", required=True, help="models/ folder")
p.add_argument("--epochs", type=int, default=60)
p.add_argument("--imgsz", type=int, default=640)
p.add_argument("--batch", type=int, default=16)
p.add_argument("--device", default="cpu")
p.add_argument("--workdir", default="out/train")
a = p.parse_args()

t0 = time.time()
model = YOLO("yolo12n.yaml")
model.train(
    data=a.data,
    epochs=a.epochs,
    imgsz=a.imgsz,
    batch=a.batch,
    device=a.device,
    workers=2,
    project=a.workdir,
    name=a.name,
    exist_ok=True,
    pretrained=False,
    amp=False,
    plots=False,  # plots try to download a font
    seed=1,
    deterministic=True,
    # Augmentation: pictograms keep their handedness (no flips); the rest
    # is strong: scale, perspective, rotation, lighting, erasing (occlusion).
    fliplr=0.0,
    flipud=0.0,
    degrees=8.0,
    perspective=0.0008,
    scale=0.6,
    translate=0.15,
    hsv_h=0.02,
    hsv_s=0.6,
    hsv_v=0.5,
    erasing=0.4,
    mosaic=1.0,
)
train_s = time.time() - t0
best = os.path.join(a.workdir, a.name, "weights", "best.pt")
model = YOLO(best)
metrics = model.val(data=a.data, imgsz=a.imgsz, device=a.device, plots=False, split="val")
onnx_path = model.export(format="onnx", imgsz=a.imgsz, simplify=False, dynamic=False, opset=17)
os.makedirs(a.out, exist_ok=True)
dst = os.path.join(a.out, f"{a.name}.onnx")
shutil.copy(onnx_path, dst)
card = {
    "model": f"{a.name}.onnx",
    "architecture": "YOLOv12n (ultralytics yolo12n.yaml), trained from scratch",
    "data": os.path.abspath(a.data),
    "epochs": a.epochs,
    "imgsz": a.imgsz,
    "device": a.device,
    "train_seconds": round(train_s),
    "val_precision": float(metrics.box.mp),
    "val_recall": float(metrics.box.mr),
    "val_map50": float(metrics.box.map50),
    "val_map50_95": float(metrics.box.map),
    "command": " ".join(sys.argv),
}
with open(os.path.join(a.out, f"{a.name}.json"), "w") as f:
    json.dump(card, f, indent=2)
print(json.dumps(card, indent=2))
