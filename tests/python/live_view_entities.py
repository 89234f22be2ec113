"""Feeds one message of every kind the live view takes (plus broken ones)
into nodes/live-view/live_view.py, saves the recording to argv[1] (and
streams it to the URL argv[2], if given), reads the file back with the
rerun SDK and prints what it holds as JSON. Run by tests/live_view.rs."""

import json
import os
import sys

import pyarrow as pa
import rerun as rr

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "../../nodes/live-view"))
import live_view  # noqa: E402


def msg(d):
    return pa.array([d])


def frame(cam, i):
    return {"camera_id": cam, "frame_index": i, "timestamp": 1.0 + i, "host_timestamp": 1.7e9 + i}


def image(w, h, cam):
    return {"width": w, "height": h, "encoding": "bgr8", "data": bytes(w * h * 3), "frame": frame(cam, 1)}


def bbox(label, x):
    return {"x": x, "y": 10.0, "width": 20.0, "height": 30.0, "confidence": 0.9, "label": label}


def pose(x):
    return {"position": {"x": x, "y": 0.0, "z": 0.05}, "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}}


out = sys.argv[1]
# Optional: also stream to a viewer (or `rerun --save` server) at this URL.
connect = sys.argv[2] if len(sys.argv) > 2 else ""
live_view.start_recording(out, connect, False)
view = live_view.LiveView()
view.on_input("fixation", msg({"id": 1, "timestamp": 1.0, "host_timestamp": 1.7e9, "norm_x": 0.5, "norm_y": 0.5, "duration_ms": 300.0, "dispersion_deg": 1.0, "confidence": 0.9, "method": "2d"}))
view.on_input("world_image", msg(image(64, 48, "world")))
view.on_input("fixation", msg({"id": 1, "timestamp": 1.1, "host_timestamp": 1.7e9 + 0.1, "norm_x": 0.5, "norm_y": 0.25, "duration_ms": 400.0, "dispersion_deg": 1.0, "confidence": 0.9, "method": "2d"}))
dets = {"boxes": [bbox("drink", 5.0)], "class_ids": [0], "frame": frame("world", 1), "image_width": 64, "image_height": 48, "model": "m"}
view.on_input("pictograms", msg(dets))
view.on_input("robot_color", msg(image(64, 48, "robot")))
depth = {"width": 4, "height": 2, "encoding": "mono16", "data": bytes(16), "depth_scale": 0.001, "frame": frame("robot", 1)}
view.on_input("robot_depth", msg(depth))
intr = {"width": 64, "height": 48, "fx": 50.0, "fy": 50.0, "ppx": 32.0, "ppy": 24.0, "model": "none", "coeffs": []}
view.on_input("camera_info", msg({"camera_id": "robot", "color": intr, "depth": intr, "color_from_depth": None, "depth_scale": 0.001, "base_from_camera": None, "timestamp": 1.0}))
view.on_input("detections", msg({**dets, "boxes": [bbox("cup", 5.0), bbox("bottle", 30.0)], "class_ids": [1, 2], "frame": frame("robot", 1)}))
match = {"selection_id": 4, "task": "drink", "role": "primary", "method": "comparative", "accepted": True, "object": bbox("cup", 5.0), "class_id": 1, "rejection": "", "good_matches": 20, "inliers": 12, "score": 12.0, "robot_frame": frame("robot", 1), "card": [6.0, 12.0, 14.0, 12.0, 14.0, 20.0, 6.0, 20.0]}
view.on_input("match_result", msg(match))
view.on_input("match_result", msg({**match, "accepted": False, "object": None, "rejection": "best box has 3 inliers", "card": []}))
points = {"points": bytes(24), "width": 2, "height": 1}
view.on_input("goal", msg({"goal_id": "selection-4", "selection_id": 4, "task": "drink", "frame_id": "base", "target": pose(0.5), "extent": {"x": 0.1, "y": 0.1, "z": 0.1}, "points": points, "secondary_target": None, "timestamp": 1.7e9 + 2}))
view.on_input("goal_status", msg({"goal_id": "selection-4", "status": "succeeded", "message": "", "timestamp": 1.7e9 + 3}))
view.on_input("cue", msg({"kind": "sent", "task": "drink", "text": "drink — sent", "selection_id": 4, "timestamp": 1.7e9 + 2}))
# Broken messages: counted, never fatal.
view.on_input("world_image", msg({**image(64, 48, "world"), "data": bytes(10)}))
view.on_input("goal", msg({"goal_id": "g", "selection_id": 4, "task": "drink", "frame_id": "base", "target": pose(0.5), "extent": {"x": 0.1, "y": 0.1, "z": 0.1}, "points": {"points": bytes(5), "width": 2, "height": 1}, "secondary_target": None, "timestamp": 1.0}))
view.on_input("nonsense", msg({"a": 1}))
rr.disconnect()

from rrd_entities import entities  # noqa: E402

print(json.dumps({"entities": entities(out), "received": view.counters.received, "dropped": view.counters.dropped, "events": view.counters.events}, sort_keys=True))
