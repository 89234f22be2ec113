#!/usr/bin/env python3
"""Renders a live-view recording in a headless rerun viewer and saves a
screenshot: what the researcher sees, from a real run.

    screenshot.py RECORDING.rrd OUT.png [--at SECONDS] [--size 1600x1000]

`--at`: seconds after the recording's first frame (default: its end).
Needs a Vulkan adapter; without a GPU, Mesa's lavapipe (Debian package
mesa-vulkan-drivers) does.
"""

import argparse
import os
import socket
import sys
import time

import pyarrow as pa
import rerun as rr
from rerun.experimental import ViewerClient


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("recording")
    ap.add_argument("out")
    ap.add_argument("--at", type=float, default=None)
    ap.add_argument("--settle", type=float, default=8.0, help="seconds to let the viewer load and paint")
    args = ap.parse_args()
    first = last = None
    for chunk in rr.chunk.RrdReader(args.recording).stream():
        batch = chunk.to_record_batch()
        if "host" in batch.schema.names:
            ts = [t / 1e9 for t in batch.column("host").cast(pa.int64()).to_pylist() if t is not None]
            if ts:
                first = min(ts + ([first] if first else []))
                last = max(ts + ([last] if last else []))
    if first is None:
        sys.exit(f"{args.recording}: nothing on the host timeline")
    at = last if args.at is None else min(first + args.at, last)
    viewer = ViewerClient.spawn(headless=True, port=free_port(), hide_welcome_screen=True)
    try:
        viewer.open(os.path.abspath(args.recording))
        time.sleep(args.settle)
        viewer.set_time("host", timestamp=at, play_state="paused")
        time.sleep(2.0)
        viewer.save_screenshot(os.path.abspath(args.out))
    finally:
        viewer.quit()
    print(f"{args.out}: {args.recording} at {at - first:.1f} s of {last - first:.1f} s")


if __name__ == "__main__":
    main()
