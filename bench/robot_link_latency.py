"""Command latency and control-loop rate of the real-robot programs, on loopback.

Runs ``terraclean robot-sim`` (the firmware on the simulated robot, with the
MJPEG camera) and ``terraclean control`` (camera -> detector -> executive ->
link) as two processes, as on a real setup, until the territory is cleared.
Then it joins the two command logs, which stamp every WHEEL_SPEED on the same
machine clock (CLOCK_MONOTONIC):

- control's log: ``mono`` when the executive's command was handed to the link;
- robot-sim's ``--command-log``: ``received`` when the datagram's bytes reached
  the RobotCore, ``applied`` when the robot's control tick (60 Hz) drove it.

and prints the latency decide -> received and decide -> applied (median,
p99, max), the control loop's period (from successive commands) and how often
it ran late, and the frame age the loop saw.

    .venv/bin/python bench/robot_link_latency.py [--scenario kegelring] [--rate 30] [--cli PATH]
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def free_port(kind: int) -> int:
    with socket.socket(socket.AF_INET, kind) as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def quantile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * (len(ordered) - 1)))]


def describe(name: str, values: list[float], unit: float = 1000.0, suffix: str = "ms") -> str:
    return (
        f"{name}: n={len(values)} median {statistics.median(values) * unit:.2f} {suffix}, "
        f"p99 {quantile(values, 0.99) * unit:.2f} {suffix}, max {max(values) * unit:.2f} {suffix}"
    )


def join_commands(sent: list[dict], arrived: list[dict]) -> list[tuple[dict, dict]]:
    """Pairs each command robot-sim accepted with the one control sent: same
    sequence number, the latest one sent before it arrived (sequences wrap at 256)."""
    pairs = []
    start = 0
    for record in arrived:
        best = None
        for index in range(start, len(sent)):
            if sent[index]["mono"] > record["received"]:
                break
            if sent[index]["seq"] == record["seq"]:
                best = index
        if best is not None:
            pairs.append((sent[best], record))
            start = best + 1
    return pairs


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scenario", default="kegelring")
    parser.add_argument("--rate", type=float, default=30.0, help="control rate [Hz]")
    parser.add_argument("--cli", default=shutil.which("terraclean", path=str(Path(sys.executable).parent)) or "terraclean")
    parser.add_argument("--timeout", type=float, default=150.0, help="wall-clock limit [s]")
    args = parser.parse_args()

    with tempfile.TemporaryDirectory() as scratch:
        work = Path(scratch)
        link_port, camera_port = free_port(socket.SOCK_DGRAM), free_port(socket.SOCK_STREAM)
        robot = subprocess.Popen(
            [args.cli, "robot-sim", "--scenario", args.scenario, "--listen", f"udp://127.0.0.1:{link_port}",
             "--camera-stream", str(camera_port), "--calib-out", str(work / "cam.json"),
             "--report", str(work / "report.json"), "--command-log", str(work / "robot.jsonl")],
            stdout=subprocess.PIPE, text=True)
        assert robot.stdout is not None
        for _ in range(3):  # the link, the camera, the calibration
            print(robot.stdout.readline().rstrip())
        began = time.monotonic()
        control = subprocess.run(
            [args.cli, "control", "--camera", f"http://127.0.0.1:{camera_port}/stream.mjpg",
             "--calib", str(work / "cam.json"), "--robot", f"udp://127.0.0.1:{link_port}",
             "--scenario", args.scenario, "--rate", str(args.rate), "--log", str(work / "control.jsonl")],
            timeout=args.timeout, capture_output=True, text=True)
        wall = time.monotonic() - began
        robot.send_signal(signal.SIGTERM)
        robot.communicate(timeout=30)
        print(control.stdout.rstrip())
        report = json.loads((work / "report.json").read_text())
        lines = [json.loads(line) for line in (work / "control.jsonl").read_text().splitlines()]
        arrived = [json.loads(line) for line in (work / "robot.jsonl").read_text().splitlines()]

    sent = [line for line in lines if line["type"] == "command"]
    frames = [line for line in lines if line["type"] == "frame"]
    end = lines[-1]
    print(f"control exit {control.returncode}, outcome {end['outcome']}, {wall:.1f} s wall; robot-sim: "
          f"{report['objects']['removed']} of {report['objects']['total']} removed in {report['sim_time']:.1f} s")
    pairs = join_commands(sent, arrived)
    print(describe("latency decide -> received", [r["received"] - s["mono"] for s, r in pairs]))
    print(describe("latency decide -> applied ", [r["applied"] - s["mono"] for s, r in pairs]))
    periods = [b["mono"] - a["mono"] for a, b in zip(sent, sent[1:])]
    period = 1.0 / args.rate
    late = sum(1 for p in periods if p > 1.5 * period)
    print(describe(f"loop period (target {period * 1000:.2f} ms)", periods)
          + f", mean {statistics.fmean(periods) * 1000:.2f} ms = {1.0 / statistics.fmean(periods):.2f} Hz, "
          f"{late} of {len(periods)} over 1.5 periods")
    print(f"frames seen by the loop: {len(frames)} for {len(sent)} commands; loop summary: {json.dumps(end['loop'])}")
    return 0 if control.returncode == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
