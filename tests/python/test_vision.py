"""The overhead camera from Python and the command line: rendered frames,
detection, calibration files and calibration from the scene, and the whole
clean-up run from the synthetic camera's pixels."""

from __future__ import annotations

import json
import math
import re
import subprocess
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import terraclean
from terraclean import _core, vision


def run(cli, *args, timeout=120):
    return subprocess.run([cli, *args], capture_output=True, text=True, timeout=timeout)


@pytest.fixture(scope="module")
def ring():
    return terraclean.Scenario.load("kegelring")


@pytest.fixture(scope="module")
def camera(ring):
    return vision.Camera.framing(ring)


@pytest.fixture()
def frame_files(tmp_path, ring, camera):
    """A rendered frame as PNG and its exact calibration as JSON."""
    png = tmp_path / "frame.png"
    png.write_bytes(_core.encode_png(vision.render_camera(ring, camera=camera, seed=2)))
    calib = tmp_path / "cam.json"
    camera.calibration().save(calib)
    return png, calib


def test_render_camera_is_an_rgb_frame_reproducible_by_seed(ring, camera):
    a = vision.render_camera(ring, camera=camera, seed=1)
    assert a.shape == (720, 1280, 3) and a.dtype == np.uint8
    assert np.array_equal(a, vision.render_camera(ring, camera=camera, seed=1))
    assert not np.array_equal(a, vision.render_camera(ring, camera=camera, seed=2))
    # Without noise, frames differ only by the seed's floor texture, not by the frame index.
    clean = vision.render_camera(ring, camera=camera, noise=0.0, seed=9)
    assert np.array_equal(clean, vision.render_camera(ring, camera=camera, noise=0.0, seed=9, frame=5))


def test_detect_finds_the_scenario_in_its_frame(ring, camera):
    seen = vision.detect(vision.render_camera(ring, camera=camera), camera.calibration(), scenario=ring)
    assert seen["format"] == "terraclean-detections"
    assert seen["territory"]["circle"]["radius"] == pytest.approx(0.5, abs=0.003)
    assert len(seen["objects"]) == len(ring.objects)
    truth = [o.position for o in ring.objects]
    for found in seen["objects"]:
        assert min(math.dist(found["position"], p) for p in truth) < 0.003
        assert found["inside"]
    pose = seen["robot"]["pose"]
    assert math.dist(pose[:2], ring.robot.pose[:2]) < 0.003
    assert seen["robot"]["stale"] is False


def test_detect_rejects_a_frame_of_the_wrong_size(ring, camera):
    with pytest.raises(ValueError, match="1280x720"):
        vision.detect(np.zeros((100, 200, 3), np.uint8), camera.calibration())
    with pytest.raises(ValueError, match=r"shape \(100, 200\)"):
        vision.detect(np.zeros((100, 200), np.uint8), camera.calibration())


def test_calibration_round_trips_and_errors_name_the_field(tmp_path, camera):
    calibration = camera.calibration()
    path = tmp_path / "cam.json"
    calibration.save(path)
    again = vision.Calibration.load(path)
    assert again.to_dict() == calibration.to_dict()
    assert again.to_floor(calibration.to_image((0.2, -0.1))) == pytest.approx((0.2, -0.1), abs=1e-9)
    document = calibration.to_dict()
    document["image_size"] = [-3, 720]
    with pytest.raises(vision.CalibrationError, match=r"/image_size/0: must be a positive integer \(pixels\), got -3"):
        vision.Calibration.from_dict(document)


def test_camera_projects_and_tilts(camera):
    u, v = camera.project((0.0, 0.0))
    assert (u, v) == pytest.approx((639.5, 359.5))
    assert camera.floor_point((u, v)) == pytest.approx((0.0, 0.0), abs=1e-12)
    tilted = vision.Camera.overhead(tilt=math.radians(20), distortion=(-0.08, 0.02, 0.0, 0.0))
    x, y = tilted.floor_point(tilted.project((0.3, 0.2)))
    assert (x, y) == pytest.approx((0.3, 0.2), abs=1e-9)
    with pytest.raises(ValueError, match="distortion"):
        vision.Camera.overhead(distortion=(0.1,))


def test_detect_command_prints_detections_json(cli, frame_files):
    png, calib = frame_files
    result = run(cli, "detect", str(png), "--calib", str(calib), "--json", "--scenario", "kegelring")
    assert result.returncode == 0, result.stderr
    seen = json.loads(result.stdout)
    assert len(seen["objects"]) == 8
    assert seen["robot"]["pose"][0] == pytest.approx(-0.02, abs=0.003)
    summary = run(cli, "detect", str(png), "--calib", str(calib))
    assert "8 objects (8 inside)" in summary.stdout


def test_detect_command_draws_an_overlay(cli, frame_files, tmp_path):
    png, calib = frame_files
    overlay = tmp_path / "seen.png"
    result = run(cli, "detect", str(png), "--calib", str(calib), "--overlay", str(overlay), "-q")
    assert result.returncode == 0, result.stderr
    assert overlay.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_detect_command_errors_exit_2_and_name_the_problem(cli, frame_files, tmp_path):
    png, calib = frame_files
    missing = run(cli, "detect", str(tmp_path / "none.png"), "--calib", str(calib))
    assert missing.returncode == 2 and "cannot read image" in missing.stderr
    bad = tmp_path / "bad.json"
    document = json.loads(calib.read_text())
    document["fov"] = 3
    bad.write_text(json.dumps(document))
    unknown = run(cli, "detect", str(png), "--calib", str(bad))
    assert unknown.returncode == 2 and f"{bad}: /fov: unknown key, got 3" in unknown.stderr
    camera = run(cli, "detect", "--camera", str(tmp_path / "none.mp4"), "--calib", str(calib))
    assert camera.returncode == 2 and "cannot open camera source" in camera.stderr


def test_calibrate_command_from_the_territory_outline(cli, frame_files, tmp_path, camera):
    png, _ = frame_files
    out = tmp_path / "from-ring.json"
    result = run(cli, "calibrate", str(png), "--territory", "circle:0.5", "-o", str(out))
    assert result.returncode == 0, result.stderr
    calibration = vision.Calibration.load(out)
    for point in [(0.0, 0.0), (0.4, 0.2), (-0.3, -0.35)]:
        assert math.dist(calibration.to_floor(camera.project(point)), point) < 0.002


def test_calibrate_command_errors_leave_no_file(cli, frame_files, tmp_path):
    png, _ = frame_files
    out = tmp_path / "never.json"
    markers = run(cli, "calibrate", str(png), "--marker", "1:0,0", "--marker", "2:1,0", "--marker", "3:1,1",
                  "--marker", "4:0,1", "-o", str(out))
    assert markers.returncode == 2 and "floor marker 1 is not seen" in markers.stderr
    bad = run(cli, "calibrate", str(png), "--marker", "1:zero,0", "-o", str(out))
    assert bad.returncode == 2 and "'1:zero,0'" in bad.stderr
    both = run(cli, "calibrate", str(png), "--territory", "circle:0.5", "--marker", "1:0,0", "-o", str(out))
    assert both.returncode == 2
    assert not out.exists()


def test_simulate_command_runs_from_pixels(cli):
    result = run(cli, "simulate", "kegelring", "--perception", "vision", "--json")
    assert result.returncode == 0, result.stderr
    assert json.loads(result.stdout)["outcome"] == "cleared"
    wrong = run(cli, "simulate", "kegelring", "--perception", "sonar")
    assert wrong.returncode == 2 and "--perception must be truth or vision, got sonar" in wrong.stderr


def test_camera_options_are_refused_by_name_and_value(cli, ring):
    for option, value, message in [
        ("camera_jpeg", 101, "camera_jpeg must be a quality of 1 to 100, or 0 for none, got 101"),
        ("camera_latency", -1, "camera_latency must be 0 to 30 frames, got -1"),
        ("camera_fps", 0.0, "camera_fps must be within (0, 1000] frames per second"),
    ]:
        with pytest.raises(ValueError, match=re.escape(message)):
            terraclean.simulate(ring, perception="vision", **{option: value})
    wrong = run(cli, "simulate", "kegelring", "--perception", "vision", "--camera-jpeg", "101")
    assert wrong.returncode == 2 and "--camera-jpeg must be a quality of 1 to 100, or 0 for none, got 101" in wrong.stderr


def test_marker_height_is_a_scenario_field_checked_against_the_camera(ring):
    document = ring.to_dict()
    assert "marker_height" not in document["robot"], "written only when set"
    document["robot"]["marker_height"] = 0.1
    raised = terraclean.Scenario.from_dict(document)
    assert raised.robot.marker_height == 0.1
    assert raised.to_dict()["robot"]["marker_height"] == 0.1
    document["robot"]["marker_height"] = -0.05
    with pytest.raises(terraclean.ScenarioError, match=re.escape("/robot/marker_height: must be >= 0, got -0.05")):
        terraclean.Scenario.from_dict(document)
    document["robot"]["marker_height"] = 2.5
    above = terraclean.Scenario.from_dict(document)
    with pytest.raises(ValueError, match=re.escape("/robot/marker_height: must be below the camera's height")):
        terraclean.simulate(above, perception="vision")


def test_vision_with_every_camera_option_is_reproducible(ring):
    """A raised marker, a frame of latency and JPEG on; the same seed gives the same run."""
    document = ring.to_dict()
    document["robot"]["marker_height"] = 0.1
    raised = terraclean.Scenario.from_dict(document)
    runs = [terraclean.simulate(raised, perception="vision", seed=5, camera_jpeg=80, camera_latency=1)
            for _ in range(2)]
    assert runs[0].outcome == "cleared", runs[0].reason
    first, second = (json.loads(r.to_json()) for r in runs)
    first.pop("wall_time"), second.pop("wall_time")
    assert first == second


def test_vision_clears_kegelring_in_two_minutes_for_nine_of_ten_seeds(ring):
    """The issue's bar: at least 9 of 10 seeds, within 120 simulated seconds."""
    with ThreadPoolExecutor(max_workers=2) as pool:  # simulate() releases the GIL
        runs = list(pool.map(lambda seed: terraclean.simulate(ring, perception="vision", seed=seed), range(10)))
    cleared = [r for r in runs if r.outcome == "cleared" and r.sim_time <= 120.0]
    assert len(cleared) >= 9, [(r.outcome, r.reason) for r in runs]


def test_vision_clears_kegelring_through_a_tilted_camera(ring):
    run_ = terraclean.simulate(ring, perception="vision", camera_tilt=math.radians(20), seed=3)
    assert run_.outcome == "cleared", run_.reason


def test_marker_height_needs_a_camera_matrix(cli, frame_files, tmp_path, ring, camera):
    png, calib = frame_files
    # The exact calibration carries the camera matrix: a marker height is accepted.
    seen = vision.detect(vision.render_camera(ring, camera=camera), camera.calibration(), scenario=ring,
                         marker_height=0.0)
    assert seen["robot"] is not None
    document = json.loads(calib.read_text())
    assert document["camera_matrix"] is not None
    document["camera_matrix"] = None
    bare = tmp_path / "homography-only.json"
    bare.write_text(json.dumps(document))
    result = run(cli, "detect", str(png), "--calib", str(bare), "--marker-height", "0.1")
    assert result.returncode == 2 and "camera_matrix" in result.stderr, result.stderr
    negative = run(cli, "detect", str(png), "--calib", str(calib), "--marker-height", "-1")
    assert negative.returncode == 2 and "--marker-height must be within [0, 1) m, got -1" in negative.stderr
    with pytest.raises(ValueError, match="marker_height"):
        vision.detect(np.zeros((720, 1280, 3), np.uint8), camera.calibration(), marker_height=2.0)


BOARD = (9, 6)
SQUARE = 0.025


@pytest.fixture(scope="module")
def distorted_camera(ring):
    """The Kegelring's framing camera, tilted 20 degrees, with barrel distortion."""
    return vision.Camera.framing(ring, tilt=math.radians(20), distortion=(-0.08, 0.02, 0.0, 0.0))


@pytest.fixture(scope="module")
def board_views(distorted_camera):
    poses = vision.board_poses(distorted_camera, board=BOARD, square=SQUARE, count=15, seed=1)
    return [vision.render_chessboard(distorted_camera, board=BOARD, square=SQUARE, pose=pose, noise=1.0, seed=5,
                                     frame=i)
            for i, pose in enumerate(poses)]


def true_camera_matrix(camera):
    """The camera matrix of `camera`'s exact calibration."""
    return np.array(camera.calibration().to_dict()["camera_matrix"])


def test_render_chessboard_is_an_rgb_view_reproducible_by_seed(distorted_camera):
    pose = vision.board_poses(distorted_camera, board=BOARD, square=SQUARE, count=1, seed=4)[0]
    clean = vision.render_chessboard(distorted_camera, board=BOARD, square=SQUARE, pose=pose)
    assert clean.shape == (720, 1280, 3) and clean.dtype == np.uint8
    assert np.array_equal(clean[..., 0], clean[..., 2])  # grey
    assert {30, 225} <= set(np.unique(clean))  # black and white squares
    noisy = vision.render_chessboard(distorted_camera, board=BOARD, square=SQUARE, pose=pose, noise=1.0, seed=2)
    assert np.array_equal(noisy, vision.render_chessboard(distorted_camera, board=BOARD, square=SQUARE, pose=pose,
                                                          noise=1.0, seed=2))
    assert not np.array_equal(noisy, clean)
    assert vision.board_poses(distorted_camera, count=3, seed=4)[0] == pose
    with pytest.raises(ValueError, match="chessboard rows must be 3 to 100 inner corners, got 1"):
        vision.render_chessboard(distorted_camera, board=(9, 1), pose=pose)


def test_calibrate_lens_recovers_the_distorted_framing_camera(distorted_camera, board_views):
    lens = vision.calibrate_lens(board_views, board=BOARD, square=SQUARE)
    truth = true_camera_matrix(distorted_camera)
    found = lens.camera_matrix
    for index in [(0, 0), (1, 1), (0, 2), (1, 2)]:  # fx, fy, cx, cy within 1 %
        assert found[index] == pytest.approx(truth[index], rel=0.01)
    assert lens.rms < 0.5
    assert lens.distortion[0] == pytest.approx(-0.08, abs=0.01)
    assert lens.image_size == (1280, 720)
    assert lens.boardless == [] and all(e is not None and e < 0.5 for e in lens.view_errors)


def test_calibrate_lens_names_the_images_without_a_board(board_views):
    blank = np.full_like(board_views[0], 110)
    lens = vision.calibrate_lens([board_views[0], blank, *board_views[1:4]], board=BOARD, square=SQUARE)
    assert lens.boardless == [1] and lens.view_errors[1] is None
    with pytest.raises(vision.CalibrationError, match="found it in 2; no board found in images 1, 3"):
        vision.calibrate_lens([board_views[0], blank, board_views[1], blank], board=BOARD, square=SQUARE)


def test_lens_file_completes_into_a_floor_calibration(cli, ring, board_views, tmp_path):
    lens = vision.calibrate_lens(board_views, board=BOARD, square=SQUARE)
    lens_file = tmp_path / "lens.json"
    lens.save(lens_file)
    assert json.loads(lens_file.read_text())["image_to_floor"] is None
    with pytest.raises(vision.CalibrationError, match="null is a lens-only calibration"):
        vision.Calibration.load(lens_file)
    # The territory's outline, undistorted through the lens, fixes the floor:
    # the same lens looking straight down, as a circle needs.
    straight = vision.Camera.framing(ring, distortion=(-0.08, 0.02, 0.0, 0.0))
    png = tmp_path / "frame.png"
    png.write_bytes(_core.encode_png(vision.render_camera(ring, camera=straight, seed=2)))
    out = tmp_path / "cam.json"
    result = run(cli, "calibrate", str(png), "--scenario", "kegelring", "--lens", str(lens_file), "-o", str(out))
    assert result.returncode == 0, result.stderr
    calibration = vision.Calibration.load(out)
    for point in [(0.0, 0.0), (0.4, 0.2), (-0.3, -0.35)]:
        assert math.dist(calibration.to_floor(straight.project(point)), point) < 0.003
    small = tmp_path / "small.png"
    small.write_bytes(_core.encode_png(np.zeros((480, 640, 3), np.uint8)))
    wrong = run(cli, "calibrate", str(small), "--territory", "circle:0.5", "--lens", str(lens_file), "-o", str(out))
    assert wrong.returncode == 2 and "is for 1280x720 images, the image is 640x480" in wrong.stderr
    with pytest.raises(ValueError, match="the lens is for 1280x720 images"):
        vision.calibrate_from_markers(np.zeros((480, 640, 3), np.uint8), {1: (0, 0)}, lens=lens)


def test_calibrate_command_from_chessboard_images(cli, board_views, tmp_path):
    names = []
    for i, view in enumerate(board_views[:8]):
        names.append(tmp_path / f"board-{i}.png")
        names[-1].write_bytes(_core.encode_png(view))
    out = tmp_path / "lens.json"
    result = run(cli, "calibrate", "--chessboard", "9x6", "--square", "0.025", *map(str, names), "-o", str(out))
    assert result.returncode == 0, result.stderr
    assert "from 8 of 8 views of a 9x6 chessboard" in result.stdout
    assert "RMS reprojection error" in result.stdout
    assert json.loads(out.read_text())["camera_matrix"][0][0] == pytest.approx(1200.0, rel=0.01)
    bad = run(cli, "calibrate", "--chessboard", "9by6", "--square", "0.025", *map(str, names), "-o", str(tmp_path / "x.json"))
    assert bad.returncode == 2 and "--chessboard must be COLSxROWS" in bad.stderr and "'9by6'" in bad.stderr
    assert not (tmp_path / "x.json").exists()
