"""Drives the Pupil Capture simulator with the official Pupil client, unchanged.

Usage: official_client.py PORT. Prints one JSON line with what it saw.
"""
import json
import sys
import time

import pupil_labs.pupil_core_network_client as pcnc

port = int(sys.argv[1])
device = pcnc.Device("127.0.0.1", port)  # announces itself, reads ports, syncs clocks
result = {"version": device.request_version(), "sub_port": device.ipc_sub_port}

sub = device.subscribe(["fixations", "frame.world", "notify.frame_publishing.started"])
deadline = time.monotonic() + 10
while time.monotonic() < deadline and ("fixation_id" not in result or "frame_topic" not in result):
    msg = sub.recv_new_message(timeout_ms=500)
    if msg is None:
        continue
    if msg.topic == "fixations":
        result["fixation_topic"] = msg.payload["topic"]
        result["fixation_id"] = msg.payload["id"]
        result["fixation_norm_pos"] = list(msg.payload["norm_pos"])
    elif msg.topic == "frame.world":
        result["frame_topic"] = msg.payload["topic"]
        result["frame_size"] = [msg.payload["width"], msg.payload["height"]]

reply = device.send_notification({"subject": "frame_publishing.set_format", "format": "gray"})
result["notify_reply"] = reply
deadline = time.monotonic() + 10
while time.monotonic() < deadline and ("gray_bytes" not in result or "started_format" not in result):
    msg = sub.recv_new_message(timeout_ms=500)
    if msg is None:
        continue
    if msg.topic == "notify.frame_publishing.started":
        result["started_format"] = msg.payload["format"]
    elif msg.topic == "frame.world" and msg.payload["format"] == "gray":
        result["gray_bytes"] = len(msg.raw_data[0])

print(json.dumps(result))
