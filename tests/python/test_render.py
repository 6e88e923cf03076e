"""Pictures from Python: files, PNG bytes for Jupyter, RGB arrays."""

from __future__ import annotations

import numpy as np
import pytest

from terraclean import Scenario


def test_image_is_rgb_with_objects_and_line():
    ring = Scenario.load("kegelring")
    image = ring.image(width=400)
    assert image.shape == (400, 400, 3) and image.dtype == np.uint8
    # The boundary line (dark) is on the band just outside r = 0.5 m along +x.
    centre = 200
    scale = image.shape[1] / (2 * (0.5 + 0.05 + 0.08 * 1.0))
    line_u = int(centre + (0.5 + 0.025) * scale)
    assert image[centre, line_u].max() < 60
    # A can is drawn in a red-dominant colour (RGB order).
    can = ring.objects[0]
    u = int(centre + can.position[0] * scale)
    v = int(centre - can.position[1] * scale)
    r, g, b = (int(c) for c in image[v, u])
    assert r > g + 60 and r > b + 60


def test_png_bytes_and_jupyter_repr(tmp_path):
    ring = Scenario.load("fig12")
    assert ring.png()[:4] == b"\x89PNG"
    assert ring._repr_png_()[:4] == b"\x89PNG"
    out = tmp_path / "f.png"
    ring.render(out, width=300)
    assert out.read_bytes()[:4] == b"\x89PNG"


def test_bad_width_is_a_value_error():
    with pytest.raises(ValueError, match="width must be in"):
        Scenario.load("kegelring").image(width=3)
