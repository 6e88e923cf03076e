"""The real-robot programs end to end, on loopback: ``terraclean robot-sim``
(the robot firmware on the simulated robot, with an MJPEG overhead camera),
``terraclean control`` (camera -> detector -> executive -> radio link) and
``terraclean.RobotLink``, as separate processes talking UDP and HTTP.

The Kegelring runs take about 45 s of real time each: robot-sim runs in real
time, as a robot does.

The machine running these may be busy (two cores shared with other work), so
the tests measure what load cannot change: counts of frames and commands, the
order of events, and the robot's own simulated clock. Where a wall-clock
bound remains, it is a generous one, said so beside it; waits for an event
poll for it up to a generous deadline rather than sleep a fixed time.
"""

from __future__ import annotations

import json
import random
import selectors
import signal
import socket
import struct
import subprocess
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Iterator

import pytest

import terraclean
import terraclean.vision

TICK = 1.0 / 60.0          # robot-sim's physics step and firmware tick [s]
WATCHDOG = 0.2             # the firmware's default watchdog timeout [s]
RUN_TIMEOUT = 110.0        # wall-clock limit of one Kegelring run [s]
DEADLINE = 30.0            # generous wall-clock limit [s] for an event a test waits for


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


def end_process(process: subprocess.Popen) -> None:
    """Kills ``process`` if it still runs, and reaps it."""
    if process.poll() is None:
        process.kill()
        process.communicate(timeout=10)


class Rig:
    """The programs, proxies and sockets of one test, ended in order.

    ``finish(robot_sim)`` ends everything else in reverse order of start (a
    ``control`` still running is killed, proxies and sockets are closed), then
    stops robot-sim and returns its report. Whatever a failing test leaves
    running is ended the same way when the test ends (the ``rig`` fixture).
    """

    def __init__(self, cli: str, work: Path) -> None:
        self.cli, self.work = cli, work
        self._robot_sims: list[RobotSim] = []
        self._ends: list[Callable[[], None]] = []

    def robot_sim(self, *extra: str, camera: bool = True) -> RobotSim:
        robot_sim = RobotSim(self.cli, self.work, *extra, camera=camera)
        self._robot_sims.append(robot_sim)
        return robot_sim

    def control(self, robot_sim: RobotSim, robot_port: int, log_path: Path, *extra: str,
                camera: str | None = None) -> subprocess.Popen:
        """``start_control``, ended (killed if it still runs) by ``finish``."""
        control = start_control(self.cli, robot_sim, robot_port, log_path, *extra, camera=camera)
        self._ends.append(lambda: end_process(control))
        return control

    def keep(self, closable):
        """``closable`` (a proxy, a relay, a socket), closed by ``finish``; returns it."""
        self._ends.append(closable.close)
        return closable

    def finish(self, robot_sim: RobotSim) -> dict:
        self._end_the_rest()
        return robot_sim.stop()

    def close(self) -> None:
        self._end_the_rest()
        for robot_sim in self._robot_sims:
            robot_sim.kill()

    def _end_the_rest(self) -> None:
        while self._ends:
            self._ends.pop()()


@pytest.fixture
def rig(cli: str, tmp_path: Path) -> Iterator[Rig]:
    rig = Rig(cli, tmp_path)
    try:
        yield rig
    finally:
        rig.close()


def wait_for(condition: Callable[[], bool], what: str, deadline: float = DEADLINE) -> None:
    """Polls ``condition`` until it holds; fails, saying ``what`` it waited for, after ``deadline`` [s]."""
    give_up = time.monotonic() + deadline
    while not condition():
        if time.monotonic() > give_up:
            pytest.fail(f"waited {deadline:.0f} s for {what}")
        time.sleep(0.02)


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


def test_control_clears_the_kegelring_through_robot_sim(cli: str, tmp_path: Path, rig: Rig) -> None:
    robot_sim = rig.robot_sim()
    control = run_control(cli, tmp_path, robot_sim, robot_sim.port)
    report = rig.finish(robot_sim)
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
    # Each push is logged as it starts and ends, alternately, the counts rising to the end record's.
    pushes = [line for line in log if line["type"] in ("push", "push_end")]
    assert [line["type"] for line in pushes] == ["push", "push_end"] * (len(pushes) // 2)
    assert all(end["object"] == start["push"]["object"] for start, end in zip(pushes[::2], pushes[1::2]))
    assert pushes[-1]["pushes"] == {"attempted": log[-1]["pushes"]["attempted"],
                                    "succeeded": log[-1]["pushes"]["succeeded"]}
    assert len(pushes) // 2 >= 8 and {"start", "path", "corridor", "kind"} <= pushes[0]["push"].keys()
    # The loop is paced by the camera: one iteration per new frame, never more, and no faster than
    # the camera's 30 frames per (simulated, at most real-time) second.
    loop = log[-1]["loop"]
    assert loop["target_period"] == pytest.approx(1 / 30)
    assert 0 < loop["iterations"] <= report["camera"]["parts_sent"]
    assert loop["mean_period"] >= 0.9 * loop["target_period"]
    # A generous bound, for a busy machine: 1/30 s is the nominal period; three times it still
    # means the loop kept up with the camera rather than stalling.
    assert loop["mean_period"] <= 3 * loop["target_period"]


def test_control_clears_the_kegelring_over_a_lossy_corrupting_link(cli: str, tmp_path: Path, rig: Rig) -> None:
    robot_sim = rig.robot_sim()
    proxy = rig.keep(UdpProxy(robot_sim.port, drop=0.10, corrupt=0.01, seed=7))
    control = run_control(cli, tmp_path, robot_sim, proxy.port)
    time.sleep(1.0)   # generous: robot-sim reads what the proxy passed on within a tick (1/60 s)
    report = rig.finish(robot_sim)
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


def test_killing_control_stops_the_robot_within_the_watchdog_timeout(tmp_path: Path, rig: Rig) -> None:
    robot_sim = rig.robot_sim()
    log_path = tmp_path / "run.jsonl"
    # SIGKILL: no STOP, no goodbye.
    report = drive_then_stop(rig, robot_sim, robot_sim.port, log_path, lambda control: control.kill(),
                             settle=wait_out_the_watchdog).report
    stops = report["watchdog"]["stops"]
    assert len(stops) == 1, stops
    stop = stops[0]
    assert stop["last_command"] == report["commands"]["last_command"]
    # Target zero within timeout + one tick of the last valid command, in simulated time...
    assert WATCHDOG - 1e-6 <= stop["delay"] <= WATCHDOG + TICK + 1e-6
    # ...and the wheels at rest after the ramp-down at the acceleration limit (max 0.35 m/s at 1.5 m/s^2).
    assert stop["fired"] <= stop["wheels_zero"] <= stop["fired"] + 0.35 / 1.5 + TICK
    assert report["commands"]["stop"] == 0


def test_robot_link_drives_robot_sim_and_reads_telemetry(rig: Rig) -> None:
    robot_sim = rig.robot_sim(camera=False)
    with terraclean.RobotLink(f"udp://127.0.0.1:{robot_sim.port}") as robot:
        assert robot.telemetry(timeout=0.2) is None      # robot-sim answers once it has heard from us
        # Drive until the robot has gone 0.11 m by its odometry and sent ten telemetry frames
        # (about 0.6 s of the robot's time), however long that takes robot-sim on a busy machine.
        last = None
        give_up = time.monotonic() + DEADLINE
        while last is None or last["x"] < 0.11 or robot.counters["telemetry_received"] < 10:
            assert time.monotonic() < give_up, f"the robot did not drive 0.11 m within {DEADLINE:.0f} s: {last}"
            robot.drive(0.2, 0.2)
            last = robot.telemetry(timeout=0.05) or last
        # At full speed by then (1.5 m/s^2 reaches 0.2 m/s within 13 mm), straight ahead.
        assert last["left_speed"] == pytest.approx(0.2) and last["right_speed"] == pytest.approx(0.2)
        assert 0.1 < last["x"] < 0.25 and abs(last["y"]) < 0.01   # odometry: forwards along +x
        assert last["left_ticks"] > 400 and not last["watchdog_stopped"]   # 4000 ticks per metre
        counters = robot.counters
        assert counters["commands_sent"] > 10 and counters["telemetry_received"] >= 10
        assert counters["bad_crc"] == 0
        assert robot.stop()
        stopped = robot.telemetry(timeout=5.0)
        assert stopped is not None and stopped["stop_holds"]
    assert robot.closed
    with pytest.raises(ValueError, match="closed"):
        robot.drive(0.1, 0.1)
    report = rig.finish(robot_sim)
    assert report["commands"]["wheel_speed"] == counters["commands_sent"]
    assert report["commands"]["stop"] >= 2      # robot.stop(), then the one on leaving the block
    assert report["watchdog"]["stops"] == []


def test_robot_link_signed_and_refused(tmp_path: Path, rig: Rig) -> None:
    key = "00112233445566778899aabbccddeeff" * 2
    (tmp_path / "robot.key").write_text(key + "\n")
    robot_sim = rig.robot_sim("--key", str(tmp_path / "robot.key"), camera=False)
    # The telemetry timeouts are generous: each wait ends as soon as a frame comes (every 50 ms).
    with terraclean.RobotLink(f"udp://127.0.0.1:{robot_sim.port}", key=bytes.fromhex(key)) as robot:
        robot.drive(0.1, 0.1)
        telemetry = robot.telemetry(timeout=5.0)
        assert telemetry is not None and telemetry["signing"]
    # A PC without the key: its commands are refused (its STOPs too, unanswered).
    with terraclean.RobotLink(f"udp://127.0.0.1:{robot_sim.port}") as stranger:
        stranger.drive(0.3, 0.3)
        telemetry = stranger.telemetry(timeout=5.0)
        assert telemetry is not None and telemetry["left_speed"] < 0.3
        assert not stranger.stop()
    report = rig.finish(robot_sim)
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
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as silent:
        silent.bind(("127.0.0.1", 0))
        with terraclean.RobotLink(f"udp://127.0.0.1:{silent.getsockname()[1]}") as robot:
            waited, ran = _wait_beside(robot, timeout=2.0)
    assert waited["result"] is None and waited["until"] - waited["from"] >= 0.9 * 2.0
    # This thread ran in the middle of the wait, well after it began and before it ended: the
    # waiting thread did not hold the GIL. (Held, this thread could run only before or after.)
    middle = [t for t in ran if waited["from"] + 0.5 < t < waited["until"] - 0.5]
    assert middle, (waited, ran[:3], ran[-3:])


def _wait_beside(robot: terraclean.RobotLink, timeout: float) -> tuple[dict, list[float]]:
    """``robot.telemetry(timeout)`` in another thread, with when it began and ended
    (CLOCK_MONOTONIC s), and when this thread ran Python code meanwhile, every 10 ms."""
    waited: dict[str, object] = {}

    def wait() -> None:
        waited["from"] = time.monotonic()
        waited["result"] = robot.telemetry(timeout=timeout)
        waited["until"] = time.monotonic()

    waiter = threading.Thread(target=wait)
    waiter.start()
    ran: list[float] = []   # when this thread ran Python code, which needs the GIL
    while waiter.is_alive():
        ran.append(time.monotonic())
        time.sleep(0.01)
    waiter.join()
    return waited, ran


def test_sequence_loss_counter_matches_the_drops_exactly(rig: Rig) -> None:
    robot_sim = rig.robot_sim(camera=False)
    proxy = rig.keep(UdpProxy(robot_sim.port, drop=0.10, corrupt=0.0, seed=11))
    robot = terraclean.RobotLink(f"udp://127.0.0.1:{proxy.port}")
    for _ in range(1500):    # across the 255 -> 0 wrap five times
        robot.drive(0.0, 0.0)
        time.sleep(0.002)    # robot-sim's socket buffer holds hundreds of them, should it fall behind
    wait_for(lambda: proxy.to_robot.sent == 1500, "the proxy to pass on all 1500 commands")
    time.sleep(1.0)   # generous: robot-sim reads what the proxy passed on within a tick (1/60 s)
    sent = proxy.to_robot.sent
    report = rig.finish(robot_sim)
    assert sent == 1500
    dropped = len(proxy.to_robot.dropped)
    assert 100 < dropped < 200
    counters = report["link"]["counters"]
    assert counters["frames_ok"] == 1500 - dropped
    assert counters["sequence_lost"] == proxy.to_robot.lost_before_last_clean()
    assert counters["sequence_lost"] >= dropped - 2   # only drops after the last delivered frame go unseen


# --- How control ends: Ctrl-C, link loss, camera loss -------------------------------------------

START_BYTE = 0xD5
WHEEL_SPEED_ID, STOP_ID, TELEMETRY_ID, ACK_ID = 1, 2, 16, 17    # docs/protocol.md, "Messages"
WATCHDOG_BIT, STOP_HOLDS_BIT = 1 << 0, 1 << 1
MAX_SPEED, MAX_ACCELERATION = 0.35, 1.5      # the Kegelring robot's limits [m/s], [m/s^2]


@dataclass
class Passed:
    """One datagram the proxy saw: when (CLOCK_MONOTONIC s), which way, and whether it went through."""

    mono: float
    to_robot: bool
    data: bytes
    delivered: bool

    @property
    def message_id(self) -> int:
        assert self.data[0] == START_BYTE and len(self.data) >= 10, self.data.hex()
        return self.data[6]

    @property
    def payload(self) -> bytes:
        return self.data[7:7 + self.data[1]]

    def telemetry(self) -> dict:
        (time_ms, _, _, _, _, _, left, right, _, status, _, _) = struct.unpack("<IiifffffHHHB", self.payload)
        return {"time_ms": time_ms, "left_speed": left, "right_speed": right, "status": status}


class SnoopingProxy(UdpProxy):
    """A clean link that notes every datagram in both directions, and that can be cut:
    from cut() on it forwards nothing either way (the radio out of range)."""

    def __init__(self, robot_port: int) -> None:
        self.passed: list[Passed] = []
        self.cut_at: float | None = None
        super().__init__(robot_port, drop=0.0, corrupt=0.0, seed=0)

    def cut(self) -> None:
        self.cut_at = time.monotonic()

    def _mangle(self, data: bytes, direction: Direction) -> bytes | None:
        delivered = self.cut_at is None
        self.passed.append(Passed(time.monotonic(), direction is self.to_robot, data, delivered))
        if not delivered:
            direction.dropped.append(direction.sent)
            direction.sent += 1
            return None
        return super()._mangle(data, direction)

    def seen(self, message_id: int, to_robot: bool) -> list[Passed]:
        return [p for p in list(self.passed) if p.to_robot == to_robot and p.message_id == message_id]

    def robot_time_after_first_stop(self) -> float:
        """The robot's time [s] its telemetry has covered since the first STOP went to it (0 before)."""
        stops = self.seen(STOP_ID, to_robot=True)
        if not stops:
            return 0.0
        stamps = [p.telemetry()["time_ms"] for p in self.seen(TELEMETRY_ID, to_robot=False) if p.mono > stops[0].mono]
        return (stamps[-1] - stamps[0]) / 1000.0 if stamps else 0.0


def start_control(cli: str, robot_sim: RobotSim, robot_port: int, log_path: Path, *extra: str,
                  camera: str | None = None) -> subprocess.Popen:
    """`terraclean control` on robot-sim's camera (or `camera`), driving the robot at `robot_port`."""
    return subprocess.Popen(
        [cli, "control", "--camera", camera or robot_sim.camera_url, "--calib", str(robot_sim.calibration),
         "--robot", f"udp://127.0.0.1:{robot_port}", "--scenario", "kegelring", "--log", str(log_path), *extra],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def wait_until_driving(control: subprocess.Popen, log_path: Path, commands: int = 60, timeout: float = 40.0) -> None:
    """Returns once control has sent `commands` non-zero wheel speeds (60: two seconds of driving)."""
    deadline = time.monotonic() + timeout
    moving = 0
    while time.monotonic() < deadline and moving < commands and control.poll() is None:
        time.sleep(0.1)
        if log_path.exists():
            moving = sum(1 for line in log_path.read_text().splitlines()
                         if '"type":"command"' in line and '"left":0.0,' not in line)
    if moving < commands:
        if control.poll() is None:
            control.kill()
        out, err = control.communicate(timeout=30)
        pytest.fail(f"control did not start driving (exit {control.returncode}):\n{out}{err}")


@dataclass
class Stopped:
    """How a control run ended: its exit status and output, when it was made to stop and when it
    had exited (CLOCK_MONOTONIC s), and robot-sim's report once stopped after it."""

    returncode: int
    out: str
    err: str
    stopped_at: float
    exited_at: float
    report: dict


def drive_then_stop(rig: Rig, robot_sim: RobotSim, robot_port: int, log_path: Path,
                    stop: Callable[[subprocess.Popen], None], *extra: str, camera: str | None = None,
                    settle: Callable[[], None]) -> Stopped:
    """Starts ``control`` (``start_control``'s arguments), waits until it drives, calls ``stop`` with it
    (which must make it exit), waits for it to exit, calls ``settle``, and finishes the rig."""
    control = rig.control(robot_sim, robot_port, log_path, *extra, camera=camera)
    wait_until_driving(control, log_path)
    stopped_at = time.monotonic()
    stop(control)
    out, err = control.communicate(timeout=20)
    exited_at = time.monotonic()
    settle()
    return Stopped(control.returncode, out, err, stopped_at, exited_at, rig.finish(robot_sim))


def wait_out_the_watchdog() -> None:
    """Waits until robot-sim's watchdog has surely fired, had nothing stopped the robot."""
    # Generous: the watchdog and the ramp-down take under 0.5 s of the robot's time, and robot-sim
    # runs at most in real time (behind it on a busy machine).
    time.sleep(3.0)


def assert_ended(log: list[dict], outcome: str) -> dict:
    """The log ends with one `end` line, of `outcome`, after every frame and command; returns it."""
    assert log[0]["type"] == "start"
    end = log[-1]
    assert end["type"] == "end", end
    assert [line["type"] for line in log].count("end") == 1
    assert end["outcome"] == outcome, end
    assert all(line["mono"] <= end["mono"] for line in log)
    assert end["link"]["stops_sent"] >= 1
    return end


@pytest.mark.parametrize("signal_number", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_ctrl_c_stops_control_and_the_robot_with_stop(tmp_path: Path, rig: Rig, signal_number: int) -> None:
    robot_sim = rig.robot_sim()
    proxy = rig.keep(SnoopingProxy(robot_sim.port))
    log_path = tmp_path / "run.jsonl"

    def a_second_after_the_stop() -> None:
        # A second of the robot's time after the STOP, five watchdog timeouts: it would have fired by
        # now, had the STOP not come. Counted by the robot's clock, in its telemetry.
        wait_for(lambda: proxy.robot_time_after_first_stop() >= 1.0, "a second of telemetry after the STOP")

    stopped = drive_then_stop(rig, robot_sim, proxy.port, log_path, lambda control: control.send_signal(signal_number),
                              settle=a_second_after_the_stop)
    report, interrupted_at = stopped.report, stopped.stopped_at
    assert stopped.returncode == 1, stopped.out + stopped.err
    assert "interrupted" in stopped.err, stopped.err

    log = read_log(log_path)
    end = assert_ended(log, "interrupted")
    assert end["reason"] == "stopped by a signal"
    assert end["stop_acknowledged"], end
    commands = [line for line in log if line["type"] == "command"]
    assert commands[-1]["mono"] <= end["mono"]
    assert end["mono"] >= interrupted_at

    # On the wire: every STOP control counted went to the robot after its last WHEEL_SPEED, and was answered.
    stops = proxy.seen(STOP_ID, to_robot=True)
    assert len(stops) == end["link"]["stops_sent"]
    wheel_speeds = proxy.seen(WHEEL_SPEED_ID, to_robot=True)
    assert wheel_speeds[-1].mono < stops[0].mono
    assert interrupted_at <= stops[0].mono <= end["mono"]
    acks = [p for p in proxy.seen(ACK_ID, to_robot=False) if p.payload[0] == STOP_ID]
    assert acks and acks[0].mono >= stops[0].mono

    # The robot's telemetry after the STOP: the STOP holds, the wheels ramp to zero at the acceleration
    # limit and stay there; the watchdog never fires.
    after = [p.telemetry() for p in proxy.seen(TELEMETRY_ID, to_robot=False) if p.mono > stops[0].mono]
    assert len(after) >= 10, "robot-sim kept sending telemetry for a second"   # every 50 ms of its time
    holding = [t for t in after if t["status"] & STOP_HOLDS_BIT]
    assert holding, after[:5]
    assert not any(t["status"] & WATCHDOG_BIT for t in after), after
    zero = [t for t in holding if t["left_speed"] == 0.0 and t["right_speed"] == 0.0]
    assert zero, holding
    ramp = (zero[0]["time_ms"] - holding[0]["time_ms"]) / 1000.0
    assert ramp <= MAX_SPEED / MAX_ACCELERATION + 0.05 + 2 * TICK   # plus one telemetry period
    assert all(t["left_speed"] == 0.0 and t["right_speed"] == 0.0 for t in after if t["time_ms"] >= zero[0]["time_ms"])

    # And robot-sim's report: the STOPs arrived, every WHEEL_SPEED too, no watchdog stop.
    assert report["commands"]["stop"] == len(stops)
    assert report["commands"]["wheel_speed"] == len(commands)
    assert report["watchdog"]["stops"] == []
    assert report["link"]["counters"]["rejected"] == 0


def test_link_loss_stops_control_within_the_link_timeout(tmp_path: Path, rig: Rig) -> None:
    link_timeout = 0.5
    robot_sim = rig.robot_sim()
    proxy = rig.keep(SnoopingProxy(robot_sim.port))
    log_path = tmp_path / "run.jsonl"
    stopped = drive_then_stop(rig, robot_sim, proxy.port, log_path, lambda control: proxy.cut(),
                              "--link-timeout", str(link_timeout), settle=wait_out_the_watchdog)
    report, exited_at = stopped.report, stopped.exited_at
    assert stopped.returncode == 1, stopped.out + stopped.err
    assert "link_lost" in stopped.err and "no telemetry for" in stopped.err, stopped.err
    assert proxy.cut_at is not None

    log = read_log(log_path)
    end = assert_ended(log, "link_lost")
    assert not end["stop_acknowledged"]          # nothing comes back...
    assert end["link"]["stops_sent"] == 5        # ...so it tried five times (docs/robot.md)
    # Not before the link timeout had passed since the last telemetry it could have received...
    telemetry = [p for p in proxy.seen(TELEMETRY_ID, to_robot=False) if p.delivered]
    last_heard = telemetry[-1].mono
    assert last_heard <= proxy.cut_at
    silent_for = float(end["reason"].removeprefix("no telemetry for ").removesuffix(" s"))
    assert link_timeout <= silent_for <= link_timeout + 1.5, end["reason"]   # generous, for a loaded machine
    first_stop = proxy.seen(STOP_ID, to_robot=True)[0]
    assert first_stop.mono - last_heard >= link_timeout
    # ...and not much after: the link timeout, a control period, the five unanswered STOPs (50 ms each)
    # and a generous margin for a loaded machine.
    assert first_stop.mono - proxy.cut_at <= link_timeout + 1.5
    assert exited_at - proxy.cut_at <= link_timeout + 0.25 + 3.0

    # The STOPs never reached the robot; its watchdog stopped it once the last command timed out.
    assert report["commands"]["stop"] == 0
    assert len(proxy.seen(STOP_ID, to_robot=True)) == 5
    assert not any(p.delivered for p in proxy.seen(STOP_ID, to_robot=True))
    stops = report["watchdog"]["stops"]
    assert len(stops) == 1, stops
    assert stops[0]["last_command"] == report["commands"]["last_command"]
    assert WATCHDOG - 1e-6 <= stops[0]["delay"] <= WATCHDOG + TICK + 1e-6


def short_camera_video(cli: str, work: Path) -> tuple[Path, Path]:
    """A few seconds of the synthetic camera's frames, recorded by `simulate --perception vision`,
    and that camera's calibration."""
    scenario = terraclean.Scenario.load("kegelring").to_dict()
    scenario["time_limit"] = 3
    terraclean.Scenario.from_dict(scenario).save(str(work / "short.json"))
    video = work / "cam.mp4"
    simulate = subprocess.run([cli, "simulate", str(work / "short.json"), "--perception", "vision",
                               "--camera-video", str(video), "-q"], capture_output=True, text=True, timeout=60)
    assert video.exists() and video.stat().st_size > 0, simulate.stdout + simulate.stderr
    calibration = work / "video-cam.json"
    terraclean.vision.Camera.framing(terraclean.Scenario.load("kegelring")).calibration().save(str(calibration))
    return video, calibration


def test_camera_end_stops_control_and_the_robot(cli: str, tmp_path: Path, rig: Rig) -> None:
    # A file is read as fast as it decodes, so this camera ends within a second or so: while control
    # waits for the robot's marker, or soon after it started driving; either way it must stop.
    video, calibration = short_camera_video(cli, tmp_path)
    robot_sim = rig.robot_sim(camera=False)
    log_path = tmp_path / "run.jsonl"
    control = subprocess.run(
        [cli, "control", "--camera", str(video), "--calib", str(calibration),
         "--robot", f"udp://127.0.0.1:{robot_sim.port}", "--scenario", "kegelring", "--log", str(log_path),
         # The video's robot is not robot-sim's, and may be seen and lost again: only the camera's end counts.
         "--lost-frames", "100000"],
        capture_output=True, text=True, timeout=30)
    wait_out_the_watchdog()
    report = rig.finish(robot_sim)
    assert control.returncode == 1, control.stdout + control.stderr
    assert "camera_lost" in control.stderr and str(video) in control.stderr, control.stderr

    log = read_log(log_path)
    end = assert_ended(log, "camera_lost")
    assert end["stop_acknowledged"], end
    frames = [line for line in log if line["type"] == "frame"]
    assert frames, "control saw none of the video's frames"
    assert report["commands"]["stop"] == end["link"]["stops_sent"]
    assert report["commands"]["wheel_speed"] == sum(1 for line in log if line["type"] == "command")
    assert report["watchdog"]["stops"] == []


class CameraRelay:
    """An HTTP relay in front of robot-sim's camera stream that can freeze: from freeze() on it
    passes nothing more to the client (the connection stays open, as a hung network camera's does)
    while it still drains robot-sim's side."""

    def __init__(self, camera_port: int) -> None:
        self.camera_port = camera_port
        self.listener = socket.create_server(("127.0.0.1", 0))
        self.listener.settimeout(0.1)
        self.port = self.listener.getsockname()[1]
        self.frozen_at: float | None = None
        self.connections = 0
        self.running = True
        self.threads: list[threading.Thread] = []
        self.acceptor = threading.Thread(target=self._accept, daemon=True)
        self.acceptor.start()

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.port}/stream.mjpg"

    def freeze(self) -> None:
        self.frozen_at = time.monotonic()

    def _accept(self) -> None:
        while self.running:
            try:
                client, _ = self.listener.accept()
            except TimeoutError:
                continue
            except OSError:
                return
            self.connections += 1
            thread = threading.Thread(target=self._pump, args=(client,), daemon=True)
            thread.start()
            self.threads.append(thread)

    def _pump(self, client: socket.socket) -> None:
        with client, socket.create_connection(("127.0.0.1", self.camera_port)) as camera:
            selector = selectors.DefaultSelector()
            selector.register(client, selectors.EVENT_READ)
            selector.register(camera, selectors.EVENT_READ)
            while self.running:
                for key, _ in selector.select(timeout=0.05):
                    try:
                        data = key.fileobj.recv(65536)
                    except OSError:
                        return
                    if not data:
                        return
                    try:
                        if key.fileobj is client:
                            camera.sendall(data)
                        elif self.frozen_at is None:
                            client.sendall(data)
                    except OSError:
                        return

    def close(self) -> None:
        self.running = False
        self.acceptor.join(timeout=5)
        for thread in self.threads:
            thread.join(timeout=5)
        self.listener.close()


def test_camera_freeze_stops_control_and_the_robot(tmp_path: Path, rig: Rig) -> None:
    camera_timeout = 0.5
    robot_sim = rig.robot_sim()
    relay = rig.keep(CameraRelay(robot_sim.camera_port))
    log_path = tmp_path / "run.jsonl"
    stopped = drive_then_stop(rig, robot_sim, robot_sim.port, log_path, lambda control: relay.freeze(),
                              "--camera-timeout", str(camera_timeout), camera=relay.url, settle=wait_out_the_watchdog)
    report, exited_at = stopped.report, stopped.exited_at
    assert relay.frozen_at is not None
    assert stopped.returncode == 1, stopped.out + stopped.err
    assert "camera_lost" in stopped.err and relay.url in stopped.err, stopped.err

    log = read_log(log_path)
    end = assert_ended(log, "camera_lost")
    assert end["stop_acknowledged"], end
    frames = [line for line in log if line["type"] == "frame"]
    last_frame = frames[-1]["mono"]
    # It waited the camera timeout for a frame, no longer than that and a margin (generous, for a
    # loaded machine), and stopped.
    assert end["mono"] - last_frame >= camera_timeout
    assert end["mono"] - relay.frozen_at <= camera_timeout + 2.0
    assert exited_at - relay.frozen_at <= camera_timeout + 1.0 + 4.0   # + the grabber's 1 s for a stuck read
    assert report["commands"]["stop"] == end["link"]["stops_sent"]
    assert report["commands"]["wheel_speed"] == sum(1 for line in log if line["type"] == "command")
    # Once the camera was late by three periods, control held the robot still with zero commands every
    # period, so the link stayed fed and the watchdog never fired; the STOP came at the camera timeout.
    commands = [line for line in log if line["type"] == "command"]
    held = [c for c in commands if c["mono"] > last_frame + 4 / 30]
    assert len(held) >= 5, held   # of about 11 periods before the camera timeout: generous, for a loaded machine
    assert all(c["left"] == 0 and c["right"] == 0 for c in held), held
    assert report["watchdog"]["stops"] == []


def test_ctrl_c_while_waiting_for_the_robot_stops_control_at_once(tmp_path: Path, rig: Rig) -> None:
    robot_timeout = 60.0
    robot_sim = rig.robot_sim()
    silent = rig.keep(socket.socket(socket.AF_INET, socket.SOCK_DGRAM))   # a robot that never answers
    silent.bind(("127.0.0.1", 0))
    log_path = tmp_path / "run.jsonl"
    control = rig.control(robot_sim, silent.getsockname()[1], log_path, "--robot-timeout", str(robot_timeout))
    assert control.stdout is not None
    assert "camera" in control.stdout.readline()      # the camera is open: it waits for the robot now
    time.sleep(0.5)
    interrupted_at = time.monotonic()
    control.send_signal(signal.SIGINT)
    out, err = control.communicate(timeout=robot_timeout + 30)
    took = time.monotonic() - interrupted_at
    rig.finish(robot_sim)
    assert control.returncode == 1, out + err
    # It stopped for the signal, not for the robot timeout...
    end = assert_ended(read_log(log_path), "interrupted")
    assert end["reason"] == "stopped by a signal"
    # ...and long before that timeout would have passed: the wait was cut short, not waited out.
    # (Nominally within a period; half the timeout is a generous bound for a loaded machine.)
    assert took < robot_timeout / 2, f"control took {took:.1f} s to stop after SIGINT"
