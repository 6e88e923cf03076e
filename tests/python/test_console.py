"""The operator console in a real browser: headless Chromium (Debian's
``chromium`` and ``chromium-driver``, installed by scripts/setup.sh) driven by
Selenium, on the console of a ``simulate --realtime --ui`` run and of a
``robot-sim`` + ``control --ui`` pair on loopback. Each test saves a
screenshot of the page in its pytest temporary directory.

The runs take real time: the simulation about 45 s, the control run until the
STOP, about 10 s.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import time
import urllib.error
import urllib.request
from pathlib import Path
from typing import Callable, Iterator, TypeVar

import pytest
from selenium import webdriver
from selenium.webdriver.chrome.options import Options
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys

from test_robot_link import RobotSim, read_log

T = TypeVar("T")


def find_browser() -> tuple[str, str]:
    browser = shutil.which("chromium")
    driver = shutil.which("chromedriver")
    assert browser and driver, "the console tests need Debian's chromium and chromium-driver (scripts/setup.sh)"
    return browser, driver


@pytest.fixture(scope="module")
def browser() -> Iterator[webdriver.Chrome]:
    binary, driver_path = find_browser()
    options = Options()
    options.binary_location = binary
    for argument in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                     "--window-size=1400,1000"):
        options.add_argument(argument)
    driver = webdriver.Chrome(service=Service(driver_path), options=options)
    try:
        yield driver
    finally:
        driver.quit()


def wait_for(what: str, probe: Callable[[], T], timeout: float, poll: float = 0.1) -> T:
    """Calls `probe` until it returns something truthy; fails naming `what` after `timeout` [s]."""
    deadline = time.monotonic() + timeout
    while True:
        value = probe()
        if value:
            return value
        if time.monotonic() > deadline:
            pytest.fail(f"timed out after {timeout} s waiting for {what}")
        time.sleep(poll)


def console_url(process: subprocess.Popen, program: str) -> str:
    """The console URL `program` prints first: 'PROGRAM: console http://...?token=...'."""
    assert process.stdout is not None
    line = process.stdout.readline()
    assert line.startswith(f"{program}: console http://127.0.0.1:"), line
    url = line.split()[-1]
    assert "?token=" in url and len(url.split("?token=")[1]) == 32, url
    return url


def post(url: str) -> tuple[int, dict]:
    request = urllib.request.Request(url, method="POST")
    try:
        with urllib.request.urlopen(request, timeout=5) as answer:
            return answer.status, json.loads(answer.read())
    except urllib.error.HTTPError as error:
        return error.code, json.loads(error.read())


def text(browser: webdriver.Chrome, element_id: str) -> str:
    return browser.find_element(By.ID, element_id).text


def page_stats(browser: webdriver.Chrome) -> dict:
    return browser.execute_script("return window.consoleStats")


def test_stop_in_a_simulation_ends_its_run_as_stopped_by_operator(cli: str, tmp_path: Path) -> None:
    run_path = tmp_path / "run.json"
    process = subprocess.Popen([cli, "simulate", "kegelring", "--realtime", "--ui", "0", "-o", str(run_path)],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        url = console_url(process, "simulate")
        status, answer = post(url.replace("/?token=", "/api/stop?token="))
        assert status == 202 and answer["accepted"], answer
        out, err = process.communicate(timeout=30)
    finally:
        if process.poll() is None:
            process.kill()
            process.communicate(timeout=30)
    assert process.returncode == 1, err
    assert "stopped_by_operator: STOP from 127.0.0.1:" in err
    run = json.loads(run_path.read_text())
    assert run["outcome"] == "stopped_by_operator"
    assert run["reason"] == "STOP from " + answer["client"]
    assert run["sim_time"] < 60.0  # stopped, not run to its end (a real-time run of about 30 s)


def test_console_of_a_realtime_simulation(cli: str, browser: webdriver.Chrome, tmp_path: Path) -> None:
    run_path = tmp_path / "run.json"
    process = subprocess.Popen(
        [cli, "simulate", "kegelring", "--realtime", "--perception", "vision", "--ui", "0", "-o", str(run_path)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        url = console_url(process, "simulate")
        browser.get(url)
        wait_for("the first status", lambda: text(browser, "objects-left") not in ("", "–"), 15)
        assert text(browser, "scenario") == "kegelring-8"
        wait_for("all 8 cans seen", lambda: text(browser, "objects-left") == "8", 10)

        # The frame updates: new frames keep arriving, each newer than the last.
        first = wait_for("a camera frame", lambda: page_stats(browser)["frameIndex"] >= 0 and page_stats(browser), 15)
        later = wait_for("newer frames", lambda: (s := page_stats(browser))["framesShown"] >= first["framesShown"] + 10
                         and s, 15)
        assert later["frameIndex"] > first["frameIndex"]
        assert later["frameSize"] == [800, 450]   # the camera's 1280 x 720, scaled down
        shown, index = browser.execute_script(
            "return [document.getElementById('frame-index').textContent, window.consoleStats.frameIndex]")
        assert shown == str(index)

        wait_for("a push under way", lambda: "(" in text(browser, "state"), 30)
        browser.save_screenshot(str(tmp_path / "console-simulate.png"))

        # The objects-left count falls to 0, and the run says the same.
        wait_for("objects left to reach 0", lambda: text(browser, "objects-left") == "0", 150, poll=0.5)
        process.wait(timeout=30)
        assert process.returncode == 0, process.stderr.read() if process.stderr else ""
        wait_for("the end", lambda: text(browser, "mode") == "ended: cleared", 5)
        browser.save_screenshot(str(tmp_path / "console-simulate-end.png"))
    finally:
        if process.poll() is None:
            process.kill()
        process.communicate(timeout=30)
    run = json.loads(run_path.read_text())
    assert run["outcome"] == "cleared"
    assert sum(1 for o in run["objects"] if not o["removed"]) == int(text(browser, "objects-left")) == 0
    pushes = text(browser, "pushes")
    assert pushes.startswith(f"{run['pushes']['succeeded']} done of "), pushes
    finished = browser.find_elements(By.CSS_SELECTOR, "#events li.push_finished")
    assert len(finished) == run["pushes"]["succeeded"]
    assert browser.find_elements(By.CSS_SELECTOR, "#events li.end")


def test_console_pauses_and_stops_control_on_robot_sim(cli: str, browser: webdriver.Chrome,
                                                       tmp_path: Path) -> None:
    robot_sim = RobotSim(cli, tmp_path)
    log_path = tmp_path / "run.jsonl"
    control = subprocess.Popen(
        [cli, "control", "--camera", robot_sim.camera_url, "--calib", str(robot_sim.calibration),
         "--robot", f"udp://127.0.0.1:{robot_sim.port}", "--scenario", "kegelring", "--log", str(log_path),
         "--ui", "0"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        url = console_url(control, "control")
        base = url.split("?")[0]
        browser.get(url)
        wait_for("the robot to drive", lambda: text(browser, "state") in ("approach", "position")
                 or text(browser, "state").startswith(("approach", "push", "position")), 30)
        wait_for("telemetry", lambda: "battery" in text(browser, "telemetry") and "–" not in text(browser, "link"), 10)
        wait_for("camera frames", lambda: page_stats(browser)["framesShown"] >= 5, 15)

        # Without the token, a control request is refused and the run goes on.
        for action in ("stop", "pause"):
            status, body = post(base + "api/" + action)
            assert status == 403, body
            assert "token" in body["error"]
        status, _ = post(base + "api/stop?token=" + "0" * 32)
        assert status == 403
        time.sleep(0.5)
        assert control.poll() is None, "a token-less STOP ended the run"

        # A page opened without the token shows the view but offers no controls.
        viewer = browser.current_window_handle
        browser.switch_to.new_window("tab")
        browser.get(base)
        wait_for("the view-only page to show status", lambda: text(browser, "objects-left") not in ("", "–"), 10)
        assert not browser.find_element(By.ID, "stop").is_enabled()
        browser.close()
        browser.switch_to.window(viewer)

        # Pause: the robot holds still (zero wheel speeds go on), then Resume.
        browser.find_element(By.ID, "pause").click()
        wait_for("paused", lambda: text(browser, "mode") == "paused", 5)
        time.sleep(1.0)
        browser.find_element(By.ID, "resume").click()
        wait_for("running again", lambda: text(browser, "mode") == "running", 5)
        time.sleep(1.0)

        browser.find_element(By.ID, "stop").click()
        control.wait(timeout=20)
        wait_for("the STOP acknowledged on the page", lambda: "acknowledged by the robot" in text(browser, "control-note"), 5)
        assert text(browser, "mode") == "stopped: stopped_by_operator"
        browser.save_screenshot(str(tmp_path / "console-control-stopped.png"))
    finally:
        if control.poll() is None:
            control.kill()
        out, err = control.communicate(timeout=30)
        report = robot_sim.stop()
    assert control.returncode == 1, out + err
    assert "stopped_by_operator" in err

    log = read_log(log_path)
    operator = [line for line in log if line["type"] == "operator"]
    assert [line["action"] for line in operator] == ["pause", "resume", "stop"]
    assert all(line["client"].startswith("127.0.0.1:") for line in operator)
    end = log[-1]
    assert end["type"] == "end" and end["outcome"] == "stopped_by_operator"
    assert end["reason"] == "STOP from " + operator[-1]["client"]
    assert end["stop_acknowledged"]
    # While paused every command was zero, and it kept coming (the watchdog stayed fed).
    paused_from, paused_to = operator[0]["mono"], operator[1]["mono"]
    held = [line for line in log if line["type"] == "command" and paused_from + 0.1 < line["mono"] < paused_to]
    assert len(held) >= 20, len(held)
    assert all(line["left"] == 0 and line["right"] == 0 for line in held)
    # robot-sim saw the STOP and no watchdog stop.
    assert report["commands"]["stop"] >= 1
    assert report["watchdog"]["stops"] == []
    assert report["outcome"] != "cleared"

    # The run's log makes a report too: the same page, offline, with the operator's actions on it.
    html = tmp_path / "control.html"
    subprocess.run([cli, "report", str(log_path), "--scenario", "kegelring", "-o", str(html)], check=True)
    browser.get(html.as_uri())
    wait_for("the report", lambda: browser.execute_script("return window.reportReady"), 10)
    events = [item.text for item in browser.find_elements(By.CSS_SELECTOR, "#events li.operator")]
    assert len(events) == 3 and events[-1].endswith("stop from " + operator[-1]["client"]), events
    assert text(browser, "mode") == "stopped_by_operator"


def move_slider(browser: webdriver.Chrome, index: int) -> None:
    """Moves the timeline slider as a person would: keyboard on the focused range input."""
    slider = browser.find_element(By.ID, "slider")
    slider.click()
    slider.send_keys(Keys.HOME)
    for _ in range(index):
        slider.send_keys(Keys.ARROW_RIGHT)


def test_report_of_a_simulation_opens_offline_and_its_slider_moves(cli: str, browser: webdriver.Chrome,
                                                                   tmp_path: Path) -> None:
    run_path = tmp_path / "run.json"
    subprocess.run([cli, "simulate", "kegelring", "-q", "-o", str(run_path)], check=True)
    run = json.loads(run_path.read_text())
    html = tmp_path / "run.html"
    subprocess.run([cli, "report", str(run_path), "--scenario", "kegelring", "-o", str(html)], check=True)
    page = html.read_text()
    assert "<script src" not in page and "<link" not in page and "http://" not in page, "the report needs no server"
    assert html.stat().st_size < 5_000_000

    browser.get(html.as_uri())
    wait_for("the report", lambda: browser.execute_script("return window.reportReady"), 10)
    assert text(browser, "objects-left") == "8"
    start_picture = browser.execute_script("return document.getElementById('map').toDataURL()")
    samples = int(browser.find_element(By.ID, "slider").get_attribute("max")) + 1
    assert samples >= run["sim_time"] * 10 * 0.9      # 10 a simulated second

    slider = browser.find_element(By.ID, "slider")
    slider.click()
    slider.send_keys(Keys.END)
    assert text(browser, "objects-left") == "0"
    assert text(browser, "pushes").startswith(f"{run['pushes']['succeeded']} done of {run['pushes']['attempted']} begun")
    assert text(browser, "time").startswith(f"{run['sim_time']:.1f} s of")
    assert browser.execute_script("return document.getElementById('map').toDataURL()") != start_picture

    move_slider(browser, samples // 2)                 # half way: some cans out, some not
    left = int(text(browser, "objects-left"))
    assert 0 < left < 8, left
    browser.save_screenshot(str(tmp_path / "report-simulate.png"))


def test_report_refuses_a_run_that_does_not_replay(cli: str, tmp_path: Path) -> None:
    run_path = tmp_path / "run.json"
    subprocess.run([cli, "simulate", "kegelring", "-q", "-o", str(run_path)], check=True)
    wrong = subprocess.run([cli, "report", str(run_path), "--scenario", "fig12", "-o", str(tmp_path / "x.html")],
                           capture_output=True, text=True)
    assert wrong.returncode == 2, wrong.stdout + wrong.stderr
    assert "the replay of" in wrong.stderr and "gives" in wrong.stderr, wrong.stderr
    missing = subprocess.run([cli, "report", str(run_path), "-o", str(tmp_path / "x.html")], capture_output=True,
                             text=True)
    assert missing.returncode == 2 and "--scenario" in missing.stderr, missing.stderr
    (tmp_path / "bad.jsonl").write_text('{"type": "start", "time": 0}\n{"type": "frame"}\n')
    bad = subprocess.run([cli, "report", str(tmp_path / "bad.jsonl"), "-o", str(tmp_path / "x.html")],
                         capture_output=True, text=True)
    assert bad.returncode == 2 and "bad.jsonl:2: /type, /time" in bad.stderr, bad.stderr


def test_report_shows_inline_in_jupyter(cli: str, browser: webdriver.Chrome, tmp_path: Path) -> None:
    import terraclean

    run_path = tmp_path / "run.json"
    subprocess.run([cli, "simulate", "kegelring", "-q", "-o", str(run_path)], check=True)
    report = terraclean.report(run_path, scenario="kegelring")
    assert report.html.startswith("<!DOCTYPE html>")
    inline = report._repr_html_()
    assert inline.startswith("<iframe") and "srcdoc=" in inline
    # What a notebook shows: the cell's HTML output on a page of its own; the report runs inside its frame.
    notebook = tmp_path / "notebook.html"
    notebook.write_text("<!DOCTYPE html><html><body><div class='output'>" + inline + "</div></body></html>")
    browser.get(notebook.as_uri())
    browser.switch_to.frame(browser.find_element(By.TAG_NAME, "iframe"))
    try:
        wait_for("the inline report", lambda: text(browser, "objects-left") == "8", 10)
    finally:
        browser.switch_to.default_content()
    with pytest.raises(ValueError, match="--scenario"):
        terraclean.report(run_path)
    assert report.save(tmp_path / "saved.html").read_text() == report.html


def test_report_replays_a_run_from_pixels_with_its_recorded_camera(cli: str, tmp_path: Path) -> None:
    import terraclean

    run_path = tmp_path / "vision.json"
    subprocess.run([cli, "simulate", "kegelring", "-q", "--perception", "vision", "--camera-latency", "2",
                    "--camera-jpeg", "80", "--seed", "4", "-o", str(run_path)], check=True)
    run = json.loads(run_path.read_text())
    conditions = run["conditions"]
    assert conditions["seed"] == 4 and conditions["perception"] == "vision"
    assert conditions["camera"]["latency"] == 2 and conditions["camera"]["jpeg_quality"] == 80
    report = terraclean.report(run_path, scenario="kegelring")   # replayed from pixels, with the file's seed
    assert '"perception":"vision"' in report.html
    with pytest.raises(ValueError, match="simulated with seed 4, not 5"):
        terraclean.report(run_path, scenario="kegelring", seed=5)
