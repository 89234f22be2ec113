#!/usr/bin/env python3
"""dora node: the researcher's live view, in rerun.

Logs whatever its inputs carry, each message as it comes, on the `host`
timeline (the frame's host clock):

  world_image, fixation, pictograms   -> world/image, world/gaze, world/pictograms
  robot_color, robot_depth,            -> robot/image, robot/depth, robot/detections,
  camera_info, detections, match_result   robot/match/<role> (box), robot/card, log/matcher
  goal, goal_status                    -> base/target, base/secondary, base/object (point cloud), log/robot
  cue                                  -> cursor/state, log/cursor

Every input is optional: wire what the dataflow has. Messages are the
Arrow structs of types/eyerac/v1.yml, read by field name; a message that
does not decode is a counted drop, never a crash. Colour images are kept
as JPEG (LIVE_VIEW_JPEG_QUALITY, 80; 0: raw) at most LIVE_VIEW_IMAGE_HZ (5)
per camera, depth at most LIVE_VIEW_DEPTH_HZ (1). The recording is saved
to LIVE_VIEW_SAVE (an .rrd file; empty: not saved) and, with
LIVE_VIEW_CONNECT (e.g. rerun+http://127.0.0.1:9876/proxy), streamed to a
running viewer — both at once.
"""

import json
import os
import sys
import time

import numpy as np
import rerun as rr

SUMMARY_PREFIX = "EYERAC_SUMMARY "


class Counters:
    """The same stop-time summary the Rust nodes print (eyerac::telemetry)."""

    def __init__(self, node):
        self.node = node
        self.received, self.dropped, self.events = {}, {}, {}
        self.reported = {}

    def count(self, table, key):
        table[key] = table.get(key, 0) + 1

    def drop(self, reason, detail):
        self.count(self.dropped, reason)
        # The first few of each reason, then only the count.
        if self.dropped[reason] <= 3:
            print(f"live-view: dropped ({reason}): {detail}", file=sys.stderr, flush=True)

    def summary(self):
        return SUMMARY_PREFIX + json.dumps(
            {"node": self.node, "received": self.received, "sent": {}, "dropped": self.dropped, "events": self.events},
            sort_keys=True,
            separators=(",", ":"),
        )


def one_row(value):
    """The message: one row of a struct array."""
    if len(value) != 1:
        raise ValueError(f"{len(value)} rows, expected 1")
    row = value[0].as_py()
    if not isinstance(row, dict):
        raise ValueError("not a struct")
    return row


def image_array(m):
    """HxWxC (or HxW) uint8 of an eyerac/v1/Image, and its colour model."""
    w, h, enc, data = m["width"], m["height"], m["encoding"], m["data"]
    channels = {"bgr8": 3, "rgb8": 3, "mono8": 1}.get(enc)
    if channels is None:
        raise ValueError(f"encoding {enc!r}")
    if data is None or len(data) != w * h * channels:
        raise ValueError(f"{0 if data is None else len(data)} bytes for {w}x{h} {enc}")
    a = np.frombuffer(data, dtype=np.uint8)
    return (a.reshape(h, w) if channels == 1 else a.reshape(h, w, channels)), {"bgr8": "BGR", "rgb8": "RGB", "mono8": "L"}[enc]


def depth_array(m):
    w, h, data, scale = m["width"], m["height"], m["data"], m["depth_scale"]
    if m["encoding"] != "mono16" or data is None or len(data) != w * h * 2:
        raise ValueError(f"{m['encoding']} depth with {0 if data is None else len(data)} bytes for {w}x{h}")
    if not scale or scale <= 0:
        raise ValueError(f"depth_scale {scale}")
    return np.frombuffer(data, dtype="<u2").reshape(h, w), 1.0 / scale


def boxes(bbs):
    mins = [[b["x"], b["y"]] for b in bbs]
    sizes = [[b["width"], b["height"]] for b in bbs]
    labels = [f"{b['label']} {b['confidence']:.2f}" for b in bbs]
    return mins, sizes, labels


def set_host_time(t):
    if t and t > 0:
        rr.set_time("host", timestamp=t)


class LiveView:
    """Message -> rerun entities. Pure of dora: tests drive it directly.

    Colour images are stored as JPEG (`jpeg_quality`; 0: raw) and images
    at most `image_hz` / depth at most `depth_hz` per stream: raw frames
    at 10 Hz are ~30 MB/s, too much to keep. Everything else is logged as
    it comes."""

    def __init__(self, jpeg_quality=80, image_hz=5.0, depth_hz=1.0):
        self.world_size = None
        self.counters = Counters("live-view")
        self.jpeg_quality = jpeg_quality
        self.min_gap = {"world/image": 1.0 / image_hz if image_hz > 0 else 0.0, "robot/image": 1.0 / image_hz if image_hz > 0 else 0.0, "robot/depth": 1.0 / depth_hz if depth_hz > 0 else 0.0}
        self.last = {}

    def due(self, entity, t):
        """Whether `entity` may be logged again at time `t` (s)."""
        gap = self.min_gap.get(entity, 0.0)
        last = self.last.get(entity)
        if last is not None and t - last < gap and t >= last:
            self.counters.count(self.counters.events, "thinned-" + entity.replace("/", "-"))
            return False
        self.last[entity] = t
        return True

    def image(self, entity, m):
        img, model = image_array(m)
        if not self.due(entity, m["frame"]["host_timestamp"]):
            return
        set_host_time(m["frame"]["host_timestamp"])
        if self.jpeg_quality > 0 and model != "L":
            # Pillow wants RGB.
            rgb = img[:, :, ::-1] if model == "BGR" else img
            rr.log(entity, rr.Image(np.ascontiguousarray(rgb), color_model="RGB").compress(jpeg_quality=self.jpeg_quality))
        else:
            rr.log(entity, rr.Image(img, color_model=model))

    def world_image(self, m):
        self.image("world/image", m)
        self.world_size = (m["width"], m["height"])

    def fixation(self, m):
        set_host_time(m["host_timestamp"])
        if self.world_size is None:
            # Normal at start (gaze and frames come by different paths):
            # not bad input, but nothing to place it on yet.
            self.counters.count(self.counters.events, "gaze-before-first-frame")
            return
        w, h = self.world_size
        # Pupil's normalized coordinates: origin bottom-left.
        x, y = m["norm_x"] * w, (1.0 - m["norm_y"]) * h
        rr.log("world/gaze", rr.Points2D([[x, y]], radii=6.0, colors=[[255, 200, 0]], labels=[f"fixation {m['id']}"]))

    def pictograms(self, m):
        set_host_time(m["frame"]["host_timestamp"])
        mins, sizes, labels = boxes(m["boxes"])
        rr.log("world/pictograms", rr.Boxes2D(mins=mins, sizes=sizes, labels=labels, colors=[[0, 160, 255]] * len(mins)))

    def robot_color(self, m):
        self.image("robot/image", m)

    def robot_depth(self, m):
        depth, meter = depth_array(m)
        if not self.due("robot/depth", m["frame"]["host_timestamp"]):
            return
        set_host_time(m["frame"]["host_timestamp"])
        rr.log("robot/depth", rr.DepthImage(depth, meter=meter))

    def camera_info(self, m):
        c = m["color"]
        # Sent with every frame; logged when it changes.
        key = (c["fx"], c["fy"], c["ppx"], c["ppy"], c["width"], c["height"])
        if key == self.last.get("camera_info"):
            return
        self.last["camera_info"] = key
        # The camera in the base frame's 3D view, where it is known.
        pose = m["base_from_camera"]
        if pose:
            p, q = pose["position"], pose["orientation"]
            rr.log("base/camera", rr.Transform3D(translation=[p["x"], p["y"], p["z"]], quaternion=rr.Quaternion(xyzw=[q["x"], q["y"], q["z"], q["w"]])))
        rr.log(
            "base/camera",
            rr.Pinhole(focal_length=[c["fx"], c["fy"]], principal_point=[c["ppx"], c["ppy"]], width=c["width"], height=c["height"], image_plane_distance=0.1),
        )

    def detections(self, m):
        set_host_time(m["frame"]["host_timestamp"])
        mins, sizes, labels = boxes(m["boxes"])
        rr.log("robot/detections", rr.Boxes2D(mins=mins, sizes=sizes, labels=labels, colors=[[120, 120, 120]] * len(mins)))

    def match_result(self, m):
        set_host_time(m["robot_frame"]["host_timestamp"])
        what = f"selection {m['selection_id']} {m['task']} ({m['role']}, {m['method'] or '-'}): "
        # One entity per role: fill cup's second object does not hide the first.
        entity = f"robot/match/{m['role']}"
        if m["accepted"]:
            b = m["object"]
            rr.log(entity, rr.Boxes2D(mins=[[b["x"], b["y"]]], sizes=[[b["width"], b["height"]]], labels=[f"{m['task']}: {b['label']}"], colors=[[0, 220, 0]]))
            card = m["card"] or []
            if len(card) == 8:
                q = [[card[i], card[i + 1]] for i in range(0, 8, 2)]
                rr.log("robot/card", rr.LineStrips2D([q + [q[0]]], colors=[[255, 0, 255]]))
            rr.log("log/matcher", rr.TextLog(what + f"{b['label']}, {m['inliers']} inliers", level="INFO"))
        else:
            rr.log(entity, rr.Clear(recursive=False))
            rr.log("log/matcher", rr.TextLog(what + f"rejected: {m['rejection']}", level="WARN"))

    def goal(self, m):
        # Checked before anything is logged: a broken goal leaves no trace.
        pc = m["points"]
        data, n = pc["points"], pc["width"] * pc["height"]
        if data is None or len(data) != n * 12:
            raise ValueError(f"point cloud of {n} points with {0 if data is None else len(data)} bytes")
        set_host_time(m["timestamp"])
        p = m["target"]["position"]
        q = m["target"]["orientation"]
        rr.log("base/target", rr.Transform3D(translation=[p["x"], p["y"], p["z"]], quaternion=rr.Quaternion(xyzw=[q["x"], q["y"], q["z"], q["w"]])))
        rr.log("base/target/point", rr.Points3D([[0, 0, 0]], radii=0.01, colors=[[255, 0, 0]], labels=[f"{m['task']} ({m['goal_id']})"]))
        sec = m["secondary_target"]
        if sec:
            sp = sec["position"]
            rr.log("base/secondary", rr.Points3D([[sp["x"], sp["y"], sp["z"]]], radii=0.01, colors=[[255, 140, 0]], labels=["second object"]))
        else:
            rr.log("base/secondary", rr.Clear(recursive=False))
        rr.log("base/object", rr.Points3D(np.frombuffer(data, dtype="<f4").reshape(n, 3), radii=0.002, colors=[[0, 200, 255]]))

    def goal_status(self, m):
        set_host_time(m["timestamp"])
        level = {"aborted": "WARN", "canceled": "WARN"}.get(m["status"], "INFO")
        rr.log("log/robot", rr.TextLog(f"{m['goal_id']}: {m['status']} {m['message']}", level=level))

    def cue(self, m):
        set_host_time(m["timestamp"])
        rr.log("cursor/state", rr.TextDocument(f"**{m['kind']}** — {m['task']}: {m['text']} (selection {m['selection_id']})", media_type="text/markdown"))
        rr.log("log/cursor", rr.TextLog(f"{m['kind']}: {m['text']}", level="WARN" if m["kind"] in ("rejected", "timeout") else "INFO"))

    def on_input(self, input_id, value):
        self.counters.count(self.counters.received, input_id)
        handler = {
            "world_image": self.world_image,
            "fixation": self.fixation,
            "pictograms": self.pictograms,
            "robot_color": self.robot_color,
            "robot_depth": self.robot_depth,
            "camera_info": self.camera_info,
            "detections": self.detections,
            "match_result": self.match_result,
            "goal": self.goal,
            "goal_status": self.goal_status,
            "cue": self.cue,
        }.get(input_id)
        if handler is None:
            self.counters.drop("unknown-input", input_id)
            return
        try:
            handler(one_row(value))
        except Exception as e:  # a bad message is a counted drop
            self.counters.drop("bad-input", f"{input_id}: {type(e).__name__}: {e}")


def blueprint():
    """The layout: user's view and gaze-cursor state, robot camera with its
    decisions and depth, the base frame in 3D and the decision log."""
    import rerun.blueprint as rrb

    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Vertical(
                rrb.Spatial2DView(origin="/world", name="User's view (Pupil world camera)"),
                rrb.TextDocumentView(origin="/cursor/state", name="Gaze cursor"),
                row_shares=[4, 1],
            ),
            rrb.Vertical(
                rrb.Spatial2DView(origin="/robot", contents=["/robot/image", "/robot/detections", "/robot/match/**", "/robot/card"], name="Robot camera"),
                rrb.Spatial2DView(origin="/robot/depth", name="Robot depth"),
            ),
            rrb.Vertical(
                rrb.Spatial3DView(origin="/base", name="Robot base frame"),
                rrb.TextLogView(origin="/log", name="Decisions"),
            ),
        ),
        collapse_panels=True,
    )


def start_recording(save, connect, spawn):
    rr.init("eyerac", spawn=False)
    sinks = []
    if save:
        os.makedirs(os.path.dirname(os.path.abspath(save)), exist_ok=True)
        sinks.append(rr.FileSink(save))
    if connect:
        sinks.append(rr.GrpcSink(connect))
    if sinks:
        rr.set_sinks(*sinks)
    if spawn:
        rr.spawn(connect=not sinks)
    rr.send_blueprint(blueprint())


def main():
    from dora import Node  # here, so tests can import this module without dora

    save = os.environ.get("LIVE_VIEW_SAVE", "out/live-view.rrd")
    connect = os.environ.get("LIVE_VIEW_CONNECT", "")
    spawn = os.environ.get("LIVE_VIEW_SPAWN", "0") == "1"
    start_recording(save, connect, spawn)
    print(f"live-view: recording {save or '(not saved)'}{', streaming to ' + connect if connect else ''}", file=sys.stderr, flush=True)
    view = LiveView(
        jpeg_quality=int(os.environ.get("LIVE_VIEW_JPEG_QUALITY", "80")),
        image_hz=float(os.environ.get("LIVE_VIEW_IMAGE_HZ", "5")),
        depth_hz=float(os.environ.get("LIVE_VIEW_DEPTH_HZ", "1")),
    )
    node = Node()
    last = time.monotonic()
    for event in node:
        if event["type"] == "INPUT":
            view.on_input(event["id"], event["value"])
        elif event["type"] == "STOP":
            break
        if time.monotonic() - last > 5:
            last = time.monotonic()
            print(f"live-view: {json.dumps(view.counters.received)}", file=sys.stderr, flush=True)
    rr.disconnect()
    print(view.counters.summary(), flush=True)


if __name__ == "__main__":
    main()
