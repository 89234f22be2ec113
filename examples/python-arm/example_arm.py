#!/usr/bin/env python3
"""An EyeRAC arm node in Python: the contract of docs/robot-interface.md,
for an arm whose SDK is Python. Its "arm" is a point that moves toward the
target at SPEED_M_S; replace `Hand.step_toward` and `Hand.stop` with your
SDK's calls (and `Hand.position` with its forward kinematics). Everything
else is what the contract asks of any arm, and what tests/openarm.rs
checks of this file too (tests/dataflows/python-arm.yml).

Inputs (ids and types as the dataflows wire them):
  goal       eyerac/v1/TaskGoal    from localizer/goal              (backpressure)
  cancel     eyerac/v1/GoalCancel  from gaze-cursor/gaze-cursor/cancel    (backpressure)
  heartbeat  eyerac/v1/Heartbeat   from gaze-cursor/gaze-cursor/heartbeat (backpressure)
  tick       a dora timer, 20-50 ms
Outputs:
  goal_status  eyerac/v1/GoalStatus  to localizer/goal_status (relayed to the gaze cursor)
  arm_state    eyerac/v1/ArmState    to gaze-cursor/.../arm_state, localizer/arm_state, monitor/arm_state

Settings: ARM_HEARTBEAT_TIMEOUT_S (0.35; 0 only for rigs without a gaze
cursor), ARM_MAX_REACH_M (0.42, from ARM_SHOULDER_M "x,y,z" in the base
frame), ARM_SPEED_M_S (0.2).
"""

import math
import os
import sys
import time

import dora
import pyarrow as pa

VECTOR3 = pa.struct([("x", pa.float64()), ("y", pa.float64()), ("z", pa.float64())])
QUATERNION = pa.struct([("x", pa.float64()), ("y", pa.float64()), ("z", pa.float64()), ("w", pa.float64())])
POSE = pa.struct([("position", VECTOR3), ("orientation", QUATERNION)])
GOAL_STATUS = pa.struct([("goal_id", pa.utf8()), ("status", pa.utf8()), ("message", pa.utf8()), ("timestamp", pa.float64())])
ARM_STATE = pa.struct([("frame_id", pa.utf8()), ("ee_pose", POSE), ("moving", pa.bool_()), ("goal_id", pa.utf8()), ("timestamp", pa.float64())])
CANCEL_ALL = "*"


def setting(name, default):
    value = float(os.environ.get(name, default))
    if not math.isfinite(value) or value < 0:
        sys.exit(f"example-arm: {name} must be a non-negative number")
    return value


HEARTBEAT_TIMEOUT_S = setting("ARM_HEARTBEAT_TIMEOUT_S", 0.35)
MAX_REACH_M = setting("ARM_MAX_REACH_M", 0.42)
SPEED_M_S = setting("ARM_SPEED_M_S", 0.2)
SHOULDER_M = [float(v) for v in os.environ.get("ARM_SHOULDER_M", "0.45,-0.02,0.30").split(",")]
TOLERANCE_M = 0.005


class Hand:
    """Stands for the arm SDK: where the hand is, a step toward a point, a stop."""

    def __init__(self):
        self.position = [SHOULDER_M[0] + 0.25, SHOULDER_M[1], SHOULDER_M[2] - 0.15]
        self.moving = False

    def step_toward(self, target, dt):
        d = [t - p for t, p in zip(target, self.position)]
        n = math.sqrt(sum(v * v for v in d))
        step = min(n, SPEED_M_S * dt)
        if n > 0:
            self.position = [p + v / n * step for p, v in zip(self.position, d)]
        self.moving = step > 0
        return n - step

    def stop(self):
        self.moving = False


def one_row(struct_type, row):
    return pa.array([row], type=struct_type)


def refusal(goal, running, cancelled_early, now):
    """Why a goal must not run, or None: the contract's checks."""
    if goal["goal_id"] in cancelled_early:
        return "cancelled before it arrived"
    deadline = goal.get("deadline_host")
    if deadline is None or not math.isfinite(deadline) or now > deadline:
        return "expired: the user was told this selection is over"
    if running is not None:
        return f"busy with {running['goal_id']}"
    if goal.get("frame_id") != "base":
        return f"goal in frame {goal.get('frame_id')!r}, the arm works in 'base'"
    targets = [("target", goal["target"])] + ([("second target", goal["secondary_target"])] if goal.get("secondary_target") else [])
    for what, pose in targets:
        p = [pose["position"][k] for k in "xyz"]
        if not all(math.isfinite(v) for v in p):
            return f"{what}: pose has non-finite values"
        r = math.dist(p, SHOULDER_M)
        if r > MAX_REACH_M:
            return f"{what}: unreachable: {r:.2f} m from the shoulder, beyond the arm's {MAX_REACH_M:.2f} m reach"
        if p[2] < -0.02:
            return f"{what}: unreachable: {-p[2]:.2f} m below the base"
    return None


def main():
    node = dora.Node()
    hand = Hand()
    running = None  # {"goal_id", "waypoints", "heartbeat_at"}
    cancelled_early = []
    last_tick = time.time()

    def status(goal_id, state, message):
        print(f"example-arm: {goal_id} {state} {message}", flush=True)
        node.send_output("goal_status", one_row(GOAL_STATUS, {"goal_id": goal_id, "status": state, "message": message, "timestamp": time.time()}))

    for event in node:
        if event["type"] != "INPUT":
            continue
        now = time.time()
        try:
            message = event["value"].to_pylist()[0] if event["id"] != "tick" else None
        except (IndexError, AttributeError) as e:
            print(f"example-arm: dropped a malformed {event['id']}: {e}", file=sys.stderr)
            continue
        if event["id"] == "goal":
            why = refusal(message, running, cancelled_early, now)
            if why:
                status(message["goal_id"], "aborted", why)
                continue
            waypoints = [[message["target"]["position"][k] for k in "xyz"]]
            if message.get("secondary_target"):
                waypoints.append([message["secondary_target"]["position"][k] for k in "xyz"])
            running = {"goal_id": message["goal_id"], "waypoints": waypoints, "heartbeat_at": now}
            status(message["goal_id"], "accepted", f"{message['task']}")
            status(message["goal_id"], "executing", "moving")
        elif event["id"] == "cancel":
            goal_id = message["goal_id"]
            if running is not None and goal_id in (running["goal_id"], CANCEL_ALL):
                hand.stop()
                status(running["goal_id"], "canceled", f"cancelled: {message['reason']}")
                running = None
            elif goal_id == CANCEL_ALL:
                status(CANCEL_ALL, "canceled", "nothing running")
            else:
                cancelled_early = (cancelled_early + [goal_id])[-64:]
                status(goal_id, "canceled", "not running")
        elif event["id"] == "heartbeat":
            if running is not None and message["goal_id"] in (running["goal_id"], CANCEL_ALL):
                running["heartbeat_at"] = max(running["heartbeat_at"], now)
        elif event["id"] == "tick":
            dt = min(now - last_tick, 0.1)
            last_tick = now
            if running is not None and HEARTBEAT_TIMEOUT_S > 0 and now - running["heartbeat_at"] > HEARTBEAT_TIMEOUT_S:
                hand.stop()
                status(running["goal_id"], "aborted", f"halted: no heartbeat for {now - running['heartbeat_at']:.2f} s (the user's stop path is lost)")
                running = None
            if running is not None:
                left_m = hand.step_toward(running["waypoints"][0], dt)
                if left_m <= TOLERANCE_M:
                    running["waypoints"].pop(0)
                    if not running["waypoints"]:
                        hand.stop()
                        status(running["goal_id"], "succeeded", f"reached: hand {left_m * 100:.1f} cm from the target")
                        running = None
            else:
                hand.stop()
            x, y, z = hand.position
            state = {
                "frame_id": "base",
                "ee_pose": {"position": {"x": x, "y": y, "z": z}, "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}},
                "moving": hand.moving,
                "goal_id": running["goal_id"] if running else "",
                "timestamp": now,
            }
            node.send_output("arm_state", one_row(ARM_STATE, state))


if __name__ == "__main__":
    main()
