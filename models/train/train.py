"""Trains one EyeRAC detector from scratch, resuming where it stopped.

YOLOv12n from Ultralytics' `yolo12n.yaml` (no pretrained weights exist
here), on a data set written by `eyerac-scene export-yolo`. Ultralytics is
AGPL-3.0 and a training-time tool only: the runtime reads the ONNX file.
Run through scripts/train-models, which prepares the environment and data,
limits the time and exports the result (card.py).

With `--start`, a new run begins from a finished run's weights instead
(the object model, trained at 320 px, trained on at 640 px).
A run whose `weights/last.pt` exists resumes it (Ultralytics saves it at
every epoch's end, optimizer included), so a run that is stopped loses at
most the epoch under way. One line per epoch goes to stdout:
`EPOCH k/n  images/s  ETA  P R mAP50 mAP50-95`.
"""
import argparse
import os
import time

import torch
from ultralytics import YOLO

p = argparse.ArgumentParser()
p.add_argument("--data", required=True)
p.add_argument("--name", required=True, help="pictograms or objects")
p.add_argument("--epochs", type=int, default=60)
p.add_argument("--imgsz", type=int, default=192)
p.add_argument("--batch", type=int, default=16)
p.add_argument("--device", default="cpu")
p.add_argument("--threads", type=int, default=1)
p.add_argument("--workdir", default="out/train")
p.add_argument(
    "--start",
    help="weights a new run starts from (a finished run's, for training on at another input size); "
    "without it a new run starts from scratch",
)
a = p.parse_args()
torch.set_num_threads(a.threads)

last = os.path.join(a.workdir, a.name, "weights", "last.pt")
state = {"t": time.time(), "images": 0}


def on_train_epoch_start(trainer):
    state["t"] = time.time()


def on_fit_epoch_end(trainer):
    dt = max(time.time() - state["t"], 1e-6)
    n = len(trainer.train_loader.dataset)
    m = trainer.metrics or {}
    left = (trainer.epochs - trainer.epoch - 1) * dt
    print(
        f"EPOCH {trainer.epoch + 1}/{trainer.epochs}  {n / dt:.1f} images/s  {dt / 60:.1f} min/epoch  "
        f"ETA {left / 3600:.1f} h  P {m.get('metrics/precision(B)', 0):.3f} R {m.get('metrics/recall(B)', 0):.3f} "
        f"mAP50 {m.get('metrics/mAP50(B)', 0):.3f} mAP50-95 {m.get('metrics/mAP50-95(B)', 0):.3f}",
        flush=True,
    )


if os.path.exists(last):
    print(f"resuming {last}", flush=True)
    model = YOLO(last)
    model.add_callback("on_train_epoch_start", on_train_epoch_start)
    model.add_callback("on_fit_epoch_end", on_fit_epoch_end)
    model.train(resume=True, data=a.data, device=a.device)
else:
    model = YOLO(a.start or "yolo12n.yaml")
    model.add_callback("on_train_epoch_start", on_train_epoch_start)
    model.add_callback("on_fit_epoch_end", on_fit_epoch_end)
    model.train(
        data=a.data,
        epochs=a.epochs,
        imgsz=a.imgsz,
        batch=a.batch,
        device=a.device,
        workers=0,
        project=a.workdir,
        name=a.name,
        exist_ok=True,
        pretrained=bool(a.start),
        amp=False,
        plots=False,  # plots try to download a font
        seed=1,
        deterministic=True,
        # Pictograms keep their handedness (no flips); the rest is strong:
        # scale, perspective, rotation, lighting, erasing (occlusion). Scale
        # is held to ±40 % so the smallest cards stay above ~15 px.
        fliplr=0.0,
        flipud=0.0,
        degrees=8.0,
        perspective=0.0008,
        scale=0.4,
        translate=0.15,
        hsv_h=0.02,
        hsv_s=0.6,
        hsv_v=0.5,
        erasing=0.4,
        mosaic=1.0,
    )
