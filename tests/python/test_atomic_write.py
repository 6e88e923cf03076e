"""terraclean._atomic_write: a file written whole or not at all, flushed to the disk."""

from __future__ import annotations

import os
import stat

import pytest

from terraclean import _atomic_write
from terraclean._atomic_write import atomic_write


def test_the_new_file_replaces_the_old_one(tmp_path):
    target = tmp_path / "table.csv"
    target.write_text("old\n")
    with atomic_write(target) as temporary:
        assert temporary.parent == tmp_path and temporary != target
        assert temporary.read_bytes() == b""  # made empty, for the block to write
        temporary.write_text("new\n")
        assert target.read_text() == "old\n"  # nothing is seen before the block ends
    assert target.read_text() == "new\n"
    assert [p.name for p in tmp_path.iterdir()] == ["table.csv"]


def test_a_relative_name_is_written_in_the_working_directory(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with atomic_write("m.zip") as temporary:
        temporary.write_bytes(b"zip")
    assert (tmp_path / "m.zip").read_bytes() == b"zip"
    assert [p.name for p in tmp_path.iterdir()] == ["m.zip"]


def test_the_file_has_the_umasks_permissions(tmp_path):
    old = os.umask(0o027)
    try:
        with atomic_write(tmp_path / "figure.png") as temporary:
            temporary.write_bytes(b"png")
    finally:
        os.umask(old)
    assert stat.S_IMODE((tmp_path / "figure.png").stat().st_mode) == 0o640


def _disk_full(*arguments) -> None:
    raise OSError("disk full")


@pytest.mark.parametrize("failure", ["while writing", "at the flush", "at the rename"])
def test_a_failure_leaves_the_old_file_and_no_temporary(tmp_path, monkeypatch, failure):
    target = tmp_path / "m.zip"
    target.write_bytes(b"old")
    if failure == "at the flush":
        monkeypatch.setattr(_atomic_write.os, "fsync", _disk_full)
    if failure == "at the rename":
        monkeypatch.setattr(_atomic_write.os, "replace", _disk_full)
    with pytest.raises(OSError, match="disk full"):
        with atomic_write(target) as temporary:
            temporary.write_bytes(b"new")
            if failure == "while writing":
                _disk_full()
    assert target.read_bytes() == b"old"
    assert [p.name for p in tmp_path.iterdir()] == ["m.zip"]


def test_a_missing_directory_is_an_error_and_writes_nothing(tmp_path):
    with pytest.raises(FileNotFoundError):
        with atomic_write(tmp_path / "no" / "such" / "m.zip"):
            pytest.fail("the block must not run")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.skipif(os.name != "posix", reason="directories are flushed on POSIX systems only")
def test_the_data_is_flushed_before_the_rename_and_the_directory_after(tmp_path, monkeypatch):
    events: list[tuple[str, int]] = []
    fsync, replace = os.fsync, os.replace

    def noting_fsync(descriptor):
        events.append(("fsync", os.fstat(descriptor).st_ino))
        fsync(descriptor)

    def noting_replace(source, destination):
        events.append(("replace", os.stat(source).st_ino))
        replace(source, destination)

    monkeypatch.setattr(_atomic_write.os, "fsync", noting_fsync)
    monkeypatch.setattr(_atomic_write.os, "replace", noting_replace)
    target = tmp_path / "m.zip"
    with atomic_write(target) as temporary:
        temporary.write_bytes(b"new")
    file, directory = target.stat().st_ino, tmp_path.stat().st_ino
    assert events == [("fsync", file), ("replace", file), ("fsync", directory)]
