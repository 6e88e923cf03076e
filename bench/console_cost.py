#!/usr/bin/env python3
"""What the operator console costs the control loop, how late its frames
reach the page, and how big and quick a run report is.

    .venv/bin/python bench/console_cost.py [--runs 1] [--json console.json]

Needs the package installed with its test extras (selenium) and Debian's
chromium and chromium-driver (scripts/setup.sh).

1. **Console cost.** ``terraclean robot-sim`` + ``terraclean control`` clear
   the Kegelring on loopback, in real time, in three ways, ``--runs`` times
   each, alternating: without ``--ui``; with ``--ui`` and the page open in
   headless Chromium; with ``--ui`` and a client that asks for the event
   stream and never reads it (a dead browser). The loop's median and p99
   period come from control's own log (its ``end`` record). Target: with a
   client, the median within 2 % and the p99 within 10 % of the run without.
2. **Console latency.** In the run with the page open, the page measures each
   frame it shows: the frame's age when its status message left the console
   plus the time from that message to the image's load event (docs/console.md,
   "Frames"). Target: median under 100 ms.
3. **The report.** A simulate run of a generated 24-object scenario with a
   120 s time limit (about 2 minutes simulated), replayed into a report: its
   size (target under 5 MB) and the time from navigation start to the
   report's first drawing in headless Chromium (target under 1 s).
"""

from __future__ import annotations

import argparse
import json
import socket
import statistics
import subprocess
import sys
import sysconfig
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tests" / "python"))

from selenium import webdriver  # noqa: E402
from selenium.webdriver.chrome.options import Options  # noqa: E402
from selenium.webdriver.chrome.service import Service  # noqa: E402

from test_robot_link import RobotSim  # noqa: E402


def native_program() -> str:
    return str(Path(sysconfig.get_path("scripts")) / "terraclean")


def chromium() -> webdriver.Chrome:
    options = Options()
    options.binary_location = "/usr/bin/chromium"
    for argument in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                     "--window-size=1400,1000"):
        options.add_argument(argument)
    return webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)


def control_run(cli: str, work: Path, client: str, browser: webdriver.Chrome | None) -> dict:
    """One Kegelring run; `client` is "none", "page" or "stalled"."""
    work.mkdir(parents=True, exist_ok=True)
    robot_sim = RobotSim(cli, work)
    log = work / "run.jsonl"
    command = [cli, "control", "--camera", robot_sim.camera_url, "--calib", str(robot_sim.calibration),
               "--robot", f"udp://127.0.0.1:{robot_sim.port}", "--scenario", "kegelring", "--log", str(log)]
    if client != "none":
        command += ["--ui", "0"]
    control = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    stalled = None
    latencies: list[float] = []
    try:
        if client != "none":
            assert control.stdout is not None
            url = control.stdout.readline().split()[-1]
            host, port = url.split("/")[2].split(":")
            if client == "page":
                assert browser is not None
                browser.get(url)
            else:
                stalled = socket.create_connection((host, int(port)))
                stalled.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
                stalled.sendall(b"GET /events HTTP/1.1\r\n\r\n")   # and never read
        while control.poll() is None:
            time.sleep(0.5)
            if client == "page" and browser is not None:
                try:
                    latencies = browser.execute_script("return window.consoleStats.latencies.slice()")
                except Exception:  # the page is gone with the program
                    pass
        control.communicate(timeout=30)
    finally:
        if control.poll() is None:
            control.kill()
        if stalled is not None:
            stalled.close()
        robot_sim.stop()
    end = [json.loads(line) for line in log.read_text().splitlines()][-1]
    return {"client": client, "outcome": end["outcome"], "median_period": end["loop"]["median_period"],
            "p99_period": end["loop"]["p99_period"], "iterations": end["loop"]["iterations"],
            "latencies_ms": latencies}


def report_run(cli: str, work: Path, browser: webdriver.Chrome) -> dict:
    scenario = work / "big.json"
    subprocess.run([cli, "generate", "--seed", "7", "--objects", "24", "--territory", "circle:0.8",
                    "--min-gap", "0.05", "-o", str(scenario)], check=True)
    run = work / "run.json"
    subprocess.run([cli, "simulate", str(scenario), "-q", "-o", str(run)], check=False)
    html = work / "report.html"
    subprocess.run([cli, "report", str(run), "--scenario", str(scenario), "-o", str(html), "-q"], check=True)
    opened = []
    for _ in range(5):
        browser.get(html.as_uri())
        opened.append(browser.execute_script("return window.reportReady"))   # ms since navigation start
    return {"sim_time": json.loads(run.read_text())["sim_time"], "bytes": html.stat().st_size,
            "open_ms_median": statistics.median(opened), "open_ms": opened}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=int, default=1, help="Kegelring runs per client kind")
    parser.add_argument("--json", type=Path, help="also write the figures here")
    args = parser.parse_args()
    cli = native_program()
    browser = chromium()
    results: list[dict] = []
    try:
        with tempfile.TemporaryDirectory(prefix="console-bench-") as tmp:
            work = Path(tmp)
            for run in range(args.runs):
                for client in ("none", "page", "stalled"):
                    result = control_run(cli, work / f"{client}-{run}", client, browser)
                    results.append(result)
                    print(f"{client:8s} outcome {result['outcome']:8s} median {result['median_period'] * 1e3:.2f} ms"
                          f"  p99 {result['p99_period'] * 1e3:.2f} ms  ({result['iterations']} periods)", flush=True)
            report = report_run(cli, work, browser)
    finally:
        browser.quit()

    def median_of(client: str, key: str) -> float:
        return statistics.median(r[key] for r in results if r["client"] == client)

    summary: dict = {"runs": results, "report": report}
    base_median, base_p99 = median_of("none", "median_period"), median_of("none", "p99_period")
    for client in ("page", "stalled"):
        summary[client] = {
            "median_change_pct": 100 * (median_of(client, "median_period") / base_median - 1),
            "p99_change_pct": 100 * (median_of(client, "p99_period") / base_p99 - 1)}
        print(f"with a {client} client: median period {summary[client]['median_change_pct']:+.2f} % (target within 2 %),"
              f" p99 {summary[client]['p99_change_pct']:+.2f} % (target within 10 %)")
    latencies = [value for r in results if r["client"] == "page" for value in r["latencies_ms"]]
    if latencies:
        summary["latency_ms"] = {"median": statistics.median(latencies),
                                 "p90": sorted(latencies)[int(0.9 * (len(latencies) - 1))], "frames": len(latencies)}
        print(f"frame latency: median {summary['latency_ms']['median']:.1f} ms, p90 {summary['latency_ms']['p90']:.1f} ms"
              f" over {len(latencies)} frames (target median under 100 ms)")
    print(f"report of a {report['sim_time']:.0f} s run: {report['bytes'] / 1e6:.2f} MB (target under 5 MB), opens in"
          f" {report['open_ms_median']:.0f} ms median (target under 1000 ms)")
    if args.json:
        args.json.write_text(json.dumps(summary, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
