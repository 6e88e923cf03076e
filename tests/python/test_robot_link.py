"""The real-robot programs end to end, on loopback: ``terraclean robot-sim``
(the robot firmware on the simulated robot, with an MJPEG overhead camera),
``terraclean control`` (camera -> detector -> executive -> radio link) and
``terraclean.RobotLink``, as separate processes talking UDP and HTTP.

The Kegelring runs take about 45 s of real time each: robot-sim runs in real
time, as a robot does.
"""

from __future__ import annotations

import json
import random
import selectors
import signal
import socket
import subprocess
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

import pytest

import terraclean

TICK = 1.0 / 60.0          # robot-sim's physics step and firmware tick [s]
WATCHDOG = 0.2             # the firmware's default watchdog timeout [s]
RUN_TIMEOUT = 110.0        # wall-clock limit of one Kegelring run [s]


def free_port(kind: int) -> int:
    with socket.socket(socket.AF_INET, kind) as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


class RobotSim:
    """``terraclean robot-sim`` as a subprocess; its report once stopped."""

    def __init__(self, cli: str, work: Path, *extra: str, camera: bool = True) -> None:
        self.port = free_port(socket.SOCK_DGRAM)
        self.camera_port = free_port(socket.SOCK_STREAM) if camera else None
        self.calibration = work / "cam.json"
        self.report_path = work / "robot-sim-report.json"
        command = [cli, "robot-sim", "--scenario", "kegelring", "--listen", f"udp://127.0.0.1:{self.port}",
                   "--report", str(self.report_path), *extra]
        if camera:
            command += ["--camera-stream", str(self.camera_port), "--calib-out", str(self.calibration)]
        self.process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        assert self.process.stdout is not None
        banner = self.process.stdout.readline()
        assert "robot link on udp://127.0.0.1:" in banner, banner + self.process.stderr.read()
        if camera:
            assert "camera stream on http://" in self.process.stdout.readline()
            assert "camera calibration in" in self.process.stdout.readline()

    @property
    def camera_url(self) -> str:
        return f"http://127.0.0.1:{self.camera_port}/stream.mjpg"

    def stop(self) -> dict:
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGTERM)
        out, err = self.process.communicate(timeout=30)
        assert self.process.returncode == 0, out + err
        return json.loads(self.report_path.read_text())

    def kill(self) -> None:
        if self.process.poll() is None:
            self.process.kill()
            self.process.communicate(timeout=30)


@dataclass
class Direction:
    """What the proxy did to the packets of one direction, in order."""

    sent: int = 0
    dropped: list[int] = field(default_factory=list)    # packet indices
    corrupted: list[int] = field(default_factory=list)
    last_clean: int = -1   # index of the last packet delivered unharmed

    def lost_before_last_clean(self) -> int:
        """Packets the receiver can tell are missing: dropped or corrupted ones before
        the last one it accepted (their sequence numbers never arrive)."""
        return sum(1 for i in self.dropped + self.corrupted if i < self.last_clean)


class UdpProxy:
    """A lossy radio link between the PC (in front) and the robot (behind):
    drops and corrupts datagrams, seeded, in both directions. A corrupt
    datagram has one byte flipped in its payload or checksum, which the CRC
    always catches."""

    def __init__(self, robot_port: int, drop: float, corrupt: float, seed: int) -> None:
        self.random = random.Random(seed)
        self.drop, self.corrupt = drop, corrupt
        self.front = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.front.bind(("127.0.0.1", 0))
        self.port = self.front.getsockname()[1]
        self.back = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.back.connect(("127.0.0.1", robot_port))
        self.to_robot, self.to_pc = Direction(), Direction()
        self.pc_address: tuple[str, int] | None = None
        self.running = True
        self.thread = threading.Thread(target=self._run, daemon=True)
        self.thread.start()

    def _mangle(self, data: bytes, direction: Direction) -> bytes | None:
        index = direction.sent
        direction.sent += 1
        if self.random.random() < self.drop:
            direction.dropped.append(index)
            return None
        if self.random.random() < self.corrupt and len(data) > 7:
            mangled = bytearray(data)
            at = self.random.randrange(7, len(data))
            mangled[at] ^= self.random.randrange(1, 256)
            direction.corrupted.append(index)
            return bytes(mangled)
        direction.last_clean = index
        return data

    def _run(self) -> None:
        selector = selectors.DefaultSelector()
        selector.register(self.front, selectors.EVENT_READ)
        selector.register(self.back, selectors.EVENT_READ)
        while self.running:
            for key, _ in selector.select(timeout=0.05):
                try:
                    if key.fileobj is self.front:
                        data, self.pc_address = self.front.recvfrom(2048)
                        out = self._mangle(data, self.to_robot)
                        if out is not None:
                            self.back.send(out)
                    else:
                        data = self.back.recv(2048)
                        out = self._mangle(data, self.to_pc)
                        if out is not None and self.pc_address is not None:
                            self.front.sendto(out, self.pc_address)
                except ConnectionRefusedError:
                    pass  # the robot is not up (yet): lost, as over the air

    def close(self) -> None:
        self.running = False
        self.thread.join(timeout=5)
        self.front.close()
        self.back.close()


def run_control(cli: str, work: Path, robot_sim: RobotSim, robot_port: int, *extra: str,
                timeout: float = RUN_TIMEOUT) -> subprocess.CompletedProcess:
    return subprocess.run(
        [cli, "control", "--camera", robot_sim.camera_url, "--calib", str(robot_sim.calibration),
         "--robot", f"udp://127.0.0.1:{robot_port}", "--scenario", "kegelring", "--log", str(work / "run.jsonl"),
         *extra],
        capture_output=True, text=True, timeout=timeout)


def read_log(path: Path) -> list[dict]:
    return [json.loads(line) for line in path.read_text().splitlines()]


def assert_cleared(report: dict) -> None:
    objects = report["objects"]
    assert objects["total"] == 8
    assert objects["removed"] == 8, [o["id"] for o in objects["list"] if not o["removed"]]
    assert report["outcome"] == "cleared"


def test_control_clears_the_kegelring_through_robot_sim(cli: str, tmp_path: Path) -> None:
    robot_sim = RobotSim(cli, tmp_path)
    try:
        control = run_control(cli, tmp_path, robot_sim, robot_sim.port)
    finally:
        report = robot_sim.stop()
    assert control.returncode == 0, control.stdout + control.stderr
    assert_cleared(report)
    counters = report["link"]["counters"]
    assert counters["rejected"] == 0 and counters["sequence_lost"] == 0
    assert report["watchdog"]["stops"] == []       # control stopped it with STOP, in time
    assert report["commands"]["stop"] >= 1

    log = read_log(tmp_path / "run.jsonl")
    assert log[0]["type"] == "start" and log[-1]["type"] == "end"
    assert log[-1]["outcome"] == "cleared" and log[-1]["stop_acknowledged"]
    frames = [line for line in log if line["type"] == "frame"]
    commands = [line for line in log if line["type"] == "command"]
    assert frames[0]["detections"]["format"] == "terraclean-detections"
    assert len(commands) == report["commands"]["wheel_speed"]  # every command arrived, none twice
    assert {"time", "mono", "seq", "left", "right"} <= commands[0].keys()
    # The loop holds its rate: one command per 1/30 s on average.
    loop = log[-1]["loop"]
    assert loop["mean_period"] == pytest.approx(1 / 30, rel=0.15)


def test_control_clears_the_kegelring_over_a_lossy_corrupting_link(cli: str, tmp_path: Path) -> None:
    robot_sim = RobotSim(cli, tmp_path)
    proxy = UdpProxy(robot_sim.port, drop=0.10, corrupt=0.01, seed=7)
    try:
        control = run_control(cli, tmp_path, robot_sim, proxy.port)
        time.sleep(0.2)   # the last datagrams reach robot-sim
    finally:
        proxy.close()
        report = robot_sim.stop()
    assert control.returncode == 0, control.stdout + control.stderr
    assert_cleared(report)
    counters = report["link"]["counters"]
    # Every corrupt frame was rejected and counted as such.
    assert len(proxy.to_robot.corrupted) > 0
    assert counters["bad_crc"] == len(proxy.to_robot.corrupted)
    assert report["commands"]["wheel_speed"] + report["commands"]["stop"] + report["commands"]["heartbeat"] \
        == counters["frames_ok"]
    # Every frame that never arrived whole shows as a gap in the sequence numbers.
    assert counters["sequence_lost"] == proxy.to_robot.lost_before_last_clean()
    # And on the PC's side: telemetry frames corrupted on the way back were refused.
    pc = read_log(tmp_path / "run.jsonl")[-1]["link"]["counters"]
    assert 0 < pc["bad_crc"] <= len(proxy.to_pc.corrupted)


def test_killing_control_stops_the_robot_within_the_watchdog_timeout(cli: str, tmp_path: Path) -> None:
    robot_sim = RobotSim(cli, tmp_path)
    log_path = tmp_path / "run.jsonl"
    control = subprocess.Popen(
        [cli, "control", "--camera", robot_sim.camera_url, "--calib", str(robot_sim.calibration),
         "--robot", f"udp://127.0.0.1:{robot_sim.port}", "--scenario", "kegelring", "--log", str(log_path)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 30
        moving = 0
        while time.monotonic() < deadline and moving < 60:   # two seconds of driving
            time.sleep(0.1)
            if log_path.exists():
                moving = sum(1 for line in log_path.read_text().splitlines()
                             if '"type":"command"' in line and '"left":0.0,' not in line)
        assert moving >= 60, "control did not start driving"
        control.kill()   # SIGKILL: no STOP, no goodbye
        control.communicate(timeout=10)
        time.sleep(1.0)
    finally:
        if control.poll() is None:
            control.kill()
        report = robot_sim.stop()
    stops = report["watchdog"]["stops"]
    assert len(stops) == 1, stops
    stop = stops[0]
    assert stop["last_command"] == report["commands"]["last_command"]
    # Target zero within timeout + one tick of the last valid command, in simulated time...
    assert WATCHDOG - 1e-6 <= stop["delay"] <= WATCHDOG + TICK + 1e-6
    # ...and the wheels at rest after the ramp-down at the acceleration limit (max 0.35 m/s at 1.5 m/s^2).
    assert stop["fired"] <= stop["wheels_zero"] <= stop["fired"] + 0.35 / 1.5 + TICK
    assert report["commands"]["stop"] == 0


def test_robot_link_drives_robot_sim_and_reads_telemetry(cli: str, tmp_path: Path) -> None:
    robot_sim = RobotSim(cli, tmp_path, camera=False)
    try:
        with terraclean.RobotLink(f"udp://127.0.0.1:{robot_sim.port}") as robot:
            assert robot.telemetry(timeout=0.2) is None      # robot-sim answers once it has heard from us
            last = None
            began = time.monotonic()
            while time.monotonic() - began < 1.0:
                robot.drive(0.2, 0.2)
                last = robot.telemetry(timeout=0.05) or last
            assert last is not None
            assert last["left_speed"] == pytest.approx(0.2) and last["right_speed"] == pytest.approx(0.2)
            assert 0.1 < last["x"] < 0.25 and abs(last["y"]) < 0.01   # odometry: forwards along +x
            assert last["left_ticks"] > 400 and not last["watchdog_stopped"]
            counters = robot.counters
            assert counters["commands_sent"] > 10 and counters["telemetry_received"] >= 10
            assert counters["bad_crc"] == 0
            assert robot.stop()
            stopped = robot.telemetry(timeout=0.2)
            assert stopped is not None and stopped["stop_holds"]
        assert robot.closed
        with pytest.raises(ValueError, match="closed"):
            robot.drive(0.1, 0.1)
    finally:
        report = robot_sim.stop()
    assert report["commands"]["wheel_speed"] == counters["commands_sent"]
    assert report["commands"]["stop"] >= 2      # robot.stop(), then the one on leaving the block
    assert report["watchdog"]["stops"] == []


def test_robot_link_signed_and_refused(cli: str, tmp_path: Path) -> None:
    key = "00112233445566778899aabbccddeeff" * 2
    (tmp_path / "robot.key").write_text(key + "\n")
    robot_sim = RobotSim(cli, tmp_path, "--key", str(tmp_path / "robot.key"), camera=False)
    try:
        with terraclean.RobotLink(f"udp://127.0.0.1:{robot_sim.port}", key=bytes.fromhex(key)) as robot:
            robot.drive(0.1, 0.1)
            telemetry = robot.telemetry(timeout=0.5)
            assert telemetry is not None and telemetry["signing"]
        # A PC without the key: its commands are refused (its STOPs too, unanswered).
        with terraclean.RobotLink(f"udp://127.0.0.1:{robot_sim.port}") as stranger:
            stranger.drive(0.3, 0.3)
            telemetry = stranger.telemetry(timeout=0.3)
            assert telemetry is not None and telemetry["left_speed"] < 0.3
            assert not stranger.stop()
    finally:
        report = robot_sim.stop()
    counters = report["link"]["counters"]
    assert counters["unsigned_refused"] == 1 + 3 + 3   # the drive, then two stop() calls of 3 attempts
    assert report["commands"]["wheel_speed"] == 1 and counters["frames_ok"] == 2   # the signed drive and STOP


def test_robot_link_rejects_bad_arguments() -> None:
    with pytest.raises(ValueError, match="port"):
        terraclean.RobotLink("udp://127.0.0.1:99999")
    with pytest.raises(ValueError, match="32 bytes"):
        terraclean.RobotLink("udp://127.0.0.1:9", key=b"short")
    with terraclean.RobotLink("udp://127.0.0.1:9") as robot:
        with pytest.raises(ValueError, match="finite"):
            robot.drive(float("nan"), 0.0)


def test_robot_link_releases_the_gil_while_waiting() -> None:
    silent = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    silent.bind(("127.0.0.1", 0))
    robot = terraclean.RobotLink(f"udp://127.0.0.1:{silent.getsockname()[1]}")
    waiter = threading.Thread(target=robot.telemetry, kwargs={"timeout": 0.5})
    began = time.monotonic()
    waiter.start()
    spins = 0
    while waiter.is_alive():
        spins += 1
    waiter.join()
    assert time.monotonic() - began >= 0.45
    assert spins > 1000    # this thread ran meanwhile
    silent.close()


def test_sequence_loss_counter_matches_the_drops_exactly(cli: str, tmp_path: Path) -> None:
    robot_sim = RobotSim(cli, tmp_path, camera=False)
    proxy = UdpProxy(robot_sim.port, drop=0.10, corrupt=0.0, seed=11)
    try:
        robot = terraclean.RobotLink(f"udp://127.0.0.1:{proxy.port}")
        for _ in range(1500):    # across the 255 -> 0 wrap five times
            robot.drive(0.0, 0.0)
            time.sleep(0.0005)
        time.sleep(0.2)
        sent = proxy.to_robot.sent
    finally:
        proxy.close()
        report = robot_sim.stop()
    assert sent == 1500
    dropped = len(proxy.to_robot.dropped)
    assert 100 < dropped < 200
    counters = report["link"]["counters"]
    assert counters["frames_ok"] == 1500 - dropped
    assert counters["sequence_lost"] == proxy.to_robot.lost_before_last_clean()
    assert counters["sequence_lost"] >= dropped - 2   # only drops after the last delivered frame go unseen
