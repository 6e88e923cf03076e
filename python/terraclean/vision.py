"""The overhead camera: its model and calibration, the synthetic camera's
frames, and the detector that reads frames back into floor coordinates.

Images are NumPy arrays of shape (H, W, 3), dtype uint8, RGB. Floor
coordinates are metres, angles radians (docs/architecture.md,
"Units and frames").

>>> import terraclean, terraclean.vision as vision
>>> ring = terraclean.Scenario.load("kegelring")
>>> camera = vision.Camera.framing(ring)               # what `simulate --perception vision` uses
>>> frame = vision.render_camera(ring, camera=camera)  # (720, 1280, 3) RGB, moderate noise
>>> seen = vision.detect(frame, camera.calibration(), scenario=ring)
>>> len(seen["objects"]), seen["robot"]["stale"]
(8, False)

The lens, as for a real camera, from views of a chessboard (9 x 6 inner
corners of 25 mm here):

>>> poses = vision.board_poses(camera, board=(9, 6), square=0.025, count=15, seed=1)
>>> views = [vision.render_chessboard(camera, board=(9, 6), square=0.025, pose=p) for p in poses]
>>> lens = vision.calibrate_lens(views, board=(9, 6), square=0.025)
>>> bool(lens.rms < 0.5), len(lens.boardless)
(True, 0)
"""

from __future__ import annotations

from terraclean._core import (
    Calibration,
    CalibrationError,
    Camera,
    LensCalibration,
    board_poses,
    calibrate_from_markers,
    calibrate_lens,
    detect,
    render_camera,
    render_chessboard,
)

__all__ = [
    "Calibration",
    "CalibrationError",
    "Camera",
    "LensCalibration",
    "board_poses",
    "calibrate_from_markers",
    "calibrate_lens",
    "detect",
    "render_camera",
    "render_chessboard",
]
