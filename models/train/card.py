"""Exports a training run's best weights to ONNX with its training record.

    python card.py --run out/train/pictograms --data DATA.yaml --name pictograms \
        --imgsz 192 --roi 192 --out out/models --recipe "..."

Writes OUT/<name>.onnx and OUT/<name>.json: the `training` section of the
model card (data, recipe, epochs done, wall time, machine, validation
metrics of the best epoch). `eyerac-detect eval` adds the test, real-photo
and latency sections from the Rust detector path.
"""
import argparse
import csv
import json
import os
import platform
import shutil

from ultralytics import YOLO

p = argparse.ArgumentParser()
p.add_argument("--run", required=True)
p.add_argument("--data", required=True)
p.add_argument("--name", required=True)
p.add_argument("--imgsz", type=int, required=True)
p.add_argument("--roi", type=int, default=0)
p.add_argument("--out", required=True)
p.add_argument("--recipe", default="")
a = p.parse_args()

rows = list(csv.DictReader(open(os.path.join(a.run, "results.csv"))))
rows = [{k.strip(): v for k, v in r.items()} for r in rows]
best = max(rows, key=lambda r: 0.1 * float(r["metrics/mAP50(B)"]) + 0.9 * float(r["metrics/mAP50-95(B)"]))
model = YOLO(os.path.join(a.run, "weights", "best.pt"))
onnx_path = model.export(format="onnx", imgsz=a.imgsz, simplify=False, dynamic=False, opset=17)
os.makedirs(a.out, exist_ok=True)
shutil.copy(onnx_path, os.path.join(a.out, f"{a.name}.onnx"))
training = {
    "architecture": "YOLOv12n (Ultralytics yolo12n.yaml), trained from scratch; Ultralytics 8.3.230 (AGPL-3.0) at training time only",
    "data": a.data,
    "recipe": a.recipe,
    "seeds": {"train": "detector-train", "val": "detector-val"},
    "input_px": a.imgsz,
    "roi_px": a.roi or None,
    "epochs_done": len(rows),
    "best_epoch": int(float(best["epoch"])),
    "wall_time_s": round(float(rows[-1].get("time", 0) or 0)),
    "machine": f"{platform.machine()}, {os.cpu_count()} cores, {platform.processor() or 'cpu'}",
    "val": {
        "precision": float(best["metrics/precision(B)"]),
        "recall": float(best["metrics/recall(B)"]),
        "map50": float(best["metrics/mAP50(B)"]),
        "map50_95": float(best["metrics/mAP50-95(B)"]),
    },
    "command": "scripts/train-models",
}
with open(os.path.join(a.out, f"{a.name}.json"), "w") as f:
    json.dump({"model": f"{a.name}.onnx", "training": training}, f, indent=2)
print(json.dumps(training, indent=2))
