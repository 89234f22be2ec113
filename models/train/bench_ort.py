"""Python onnxruntime on the same model, the same preprocessing (Ultralytics'
letterbox with OpenCV, RGB, /255) and the same decoding + class-aware NMS as
the Rust detector, for scripts/bench-detector's ratio.

    python bench_ort.py MODEL IMAGE FRAMES THREADS
"""
import sys
import time

import cv2
import numpy as np
import onnxruntime as ort

model, image, frames, threads = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
so = ort.SessionOptions()
so.intra_op_num_threads = threads
s = ort.InferenceSession(model, so, providers=["CPUExecutionProvider"])
_, _, ih, iw = s.get_inputs()[0].shape
img = cv2.imread(image)


def detect(bgr, conf=0.5, iou=0.45):
    h, w = bgr.shape[:2]
    r = min(iw / w, ih / h)
    nw, nh = round(w * r), round(h * r)
    dw, dh = (iw - nw) / 2, (ih - nh) / 2
    top, left = round(dh - 0.1), round(dw - 0.1)
    x = cv2.resize(bgr, (nw, nh), interpolation=cv2.INTER_LINEAR)
    x = cv2.copyMakeBorder(x, top, ih - nh - top, left, iw - nw - left, cv2.BORDER_CONSTANT, value=(114, 114, 114))
    x = cv2.cvtColor(x, cv2.COLOR_BGR2RGB).transpose(2, 0, 1)[None].astype(np.float32) / 255.0
    out = s.run(None, {s.get_inputs()[0].name: x})[0][0]
    scores = out[4:].max(0)
    cls = out[4:].argmax(0)
    keep = scores >= conf
    boxes, scores, cls = out[:4, keep].T, scores[keep], cls[keep]
    order = np.argsort(-scores)
    kept = []
    for i in order:
        b = boxes[i]
        ok = True
        for j in kept:
            if cls[j] != cls[i]:
                continue
            c = boxes[j]
            ix = max(0, min(b[0] + b[2] / 2, c[0] + c[2] / 2) - max(b[0] - b[2] / 2, c[0] - c[2] / 2))
            iy = max(0, min(b[1] + b[3] / 2, c[1] + c[3] / 2) - max(b[1] - b[3] / 2, c[1] - c[3] / 2))
            inter = ix * iy
            if inter / (b[2] * b[3] + c[2] * c[3] - inter) > iou:
                ok = False
                break
        if ok:
            kept.append(i)
    return [(boxes[i], cls[i], scores[i]) for i in kept[:100]]


detect(img)
ms = []
for _ in range(frames):
    t0 = time.perf_counter()
    detect(img)
    ms.append((time.perf_counter() - t0) * 1e3)
ms.sort()
print(f"python {model} input {iw}x{ih} on {img.shape[1]}x{img.shape[0]}, {threads} threads: p50 {ms[len(ms) // 2]:.1f} ms, p95 {ms[int((len(ms) - 1) * 0.95)]:.1f} ms ({frames} frames)")
