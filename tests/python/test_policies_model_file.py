"""terraclean.policies.model_file: the model file's record and its atomic save."""

from __future__ import annotations

import json
import zipfile
from pathlib import Path

import pytest

from terraclean.policies import learned, model_file

SHIPPED = sorted((Path(learned.__file__).resolve().parent.parent / "models").glob("*.zip"))


class ZipModel:
    """Saves as SB3's algorithms do: a .zip into the file object it is given."""

    def save(self, file) -> None:
        with zipfile.ZipFile(file, "w") as archive:
            archive.writestr("policy.pth", b"weights")


def _record() -> dict:
    return {"format": model_file.METADATA_FORMAT, "version": model_file.METADATA_VERSION, "algo": "ppo",
            "training": {"seed": 3}}


@pytest.mark.parametrize("path", SHIPPED, ids=[p.name for p in SHIPPED])
def test_shipped_models_are_in_the_format_save_writes(path):
    assert len(SHIPPED) == 2
    record = model_file.read_metadata(path)
    assert record["format"] == model_file.METADATA_FORMAT and record["version"] == model_file.METADATA_VERSION
    with zipfile.ZipFile(path) as archive:
        entry = archive.read(model_file.METADATA_ENTRY).decode()
    assert entry == json.dumps(record, indent=2, sort_keys=True) + "\n"


def test_save_then_read_metadata(tmp_path):
    out = tmp_path / "m.zip"
    model_file.save(ZipModel(), _record(), out)
    assert model_file.read_metadata(out) == _record()
    with zipfile.ZipFile(out) as archive:
        assert archive.namelist() == ["policy.pth", model_file.METADATA_ENTRY]
        assert archive.read("policy.pth") == b"weights"
    assert [p.name for p in tmp_path.iterdir()] == ["m.zip"]


def test_a_failed_save_leaves_the_old_file(tmp_path):
    out = tmp_path / "m.zip"
    out.write_bytes(b"old")

    class Failing:
        def save(self, file) -> None:
            raise OSError("disk full")

    with pytest.raises(OSError, match="disk full"):
        model_file.save(Failing(), _record(), out)
    assert out.read_bytes() == b"old"
    assert [p.name for p in tmp_path.iterdir()] == ["m.zip"]


def test_read_metadata_refuses_other_files(tmp_path):
    with pytest.raises(FileNotFoundError):
        model_file.read_metadata(tmp_path / "missing.zip")
    (tmp_path / "text.zip").write_text("not a zip")
    with pytest.raises(ValueError, match="not a model .zip"):
        model_file.read_metadata(tmp_path / "text.zip")
    with zipfile.ZipFile(tmp_path / "plain.zip", "w") as archive:
        archive.writestr("data", "{}")
    with pytest.raises(ValueError, match="terraclean train"):
        model_file.read_metadata(tmp_path / "plain.zip")
    with zipfile.ZipFile(tmp_path / "other.zip", "w") as archive:
        archive.writestr(model_file.METADATA_ENTRY, json.dumps({"format": "something-else"}))
    with pytest.raises(ValueError, match="is not a terraclean-learned-policy record"):
        model_file.read_metadata(tmp_path / "other.zip")
