"""The overhead camera: its model and calibration, the synthetic camera's
frames, and the detector that reads frames back into floor coordinates.

Images are NumPy arrays of shape (H, W, 3), dtype uint8, RGB. Floor
coordinates are metres, angles radians (ARCHITECTURE.md, "Units and frames").

>>> import terraclean, terraclean.vision as vision
>>> ring = terraclean.Scenario.load("kegelring")
>>> camera = vision.Camera.framing(ring)               # what `simulate --perception vision` uses
>>> frame = vision.render_camera(ring, camera=camera)  # (720, 1280, 3) RGB, moderate noise
>>> seen = vision.detect(frame, camera.calibration(), scenario=ring)
>>> len(seen["objects"]), seen["robot"]["stale"]
(8, False)
"""

from __future__ import annotations

from terraclean._core import (
    Calibration,
    CalibrationError,
    Camera,
    calibrate_from_markers,
    detect,
    render_camera,
)

__all__ = [
    "Calibration",
    "CalibrationError",
    "Camera",
    "calibrate_from_markers",
    "detect",
    "render_camera",
]
