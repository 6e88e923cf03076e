"""The native `terraclean` program: exit codes and messages of the contract."""

from __future__ import annotations

import json
import subprocess

import pytest

from terraclean import Scenario


def run(cli, *args):
    return subprocess.run([cli, *args], capture_output=True, text=True, timeout=60)


def test_validate_valid_file_exits_0(cli, tmp_path, valid_dict):
    path = tmp_path / "ok.json"
    path.write_text(json.dumps(valid_dict))
    result = run(cli, "validate", str(path))
    assert result.returncode == 0, result.stderr
    assert "valid" in result.stdout


def test_validate_invalid_file_exits_2_listing_every_problem(cli, tmp_path, valid_dict):
    valid_dict["objects"][0]["radius"] = -0.1
    valid_dict["objects"][1]["id"] = "can1"
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(valid_dict))
    result = run(cli, "validate", str(path))
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert f"{path}: /objects/0/radius: must be > 0, got -0.1" in lines
    assert f'{path}: /objects/1/id: must be unique (also at /objects/0/id), got "can1"' in lines


def test_validate_garbage_bytes_exits_2(cli, tmp_path):
    path = tmp_path / "garbage.json"
    path.write_bytes(bytes(range(256)))
    result = run(cli, "validate", str(path))
    assert result.returncode == 2
    assert "malformed JSON" in result.stderr


def test_validate_missing_file_exits_2(cli, tmp_path):
    result = run(cli, "validate", str(tmp_path / "nope.json"))
    assert result.returncode == 2
    assert "no such file" in result.stderr


def test_render_example_writes_png_and_summary(cli, tmp_path):
    out = tmp_path / "k.png"
    result = run(cli, "render", "kegelring", "-o", str(out))
    assert result.returncode == 0, result.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "8 (8 circles, 0 boxes)" in result.stdout
    assert "800 x 800 px" in result.stdout


def test_render_into_missing_folder_fails_cleanly(cli, tmp_path):
    result = run(cli, "render", "kegelring", "-o", str(tmp_path / "no" / "k.png"))
    assert result.returncode == 2
    assert "k.png" in result.stderr
    assert not (tmp_path / "no").exists()


def test_generate_writes_a_valid_file(cli, tmp_path):
    out = tmp_path / "g.json"
    result = run(cli, "generate", "--seed", "1", "--objects", "10", "--territory", "circle:0.8",
                 "--min-gap", "0.22", "-o", str(out))
    assert result.returncode == 0, result.stderr
    assert len(Scenario.load(out).objects) == 10
    assert run(cli, "validate", str(out)).returncode == 0


def test_generate_impossible_exits_2_and_writes_nothing(cli, tmp_path):
    out = tmp_path / "g.json"
    result = run(cli, "generate", "--objects", "500", "--min-gap", "0.3", "--max-attempts", "300", "-o", str(out))
    assert result.returncode == 2
    assert "cannot place object" in result.stderr
    assert not out.exists()


@pytest.mark.parametrize("args", [["generate", "--territory", "blob"], ["generate", "--objects", "x"], ["frobnicate"]])
def test_bad_arguments_exit_2(cli, args):
    assert run(cli, *args).returncode == 2


def test_examples_lists_and_prints(cli):
    listing = run(cli, "examples")
    assert listing.returncode == 0
    assert "kegelring" in listing.stdout and "fig10" in listing.stdout
    printed = run(cli, "examples", "fig7")
    assert json.loads(printed.stdout)["name"].startswith("fig7")
    assert run(cli, "examples", "nope").returncode == 2


def test_negative_seed_is_refused(cli):
    assert run(cli, "generate", "--seed", "-1").returncode == 2


def test_invalid_utf8_name_is_not_an_internal_error(cli):
    result = subprocess.run([cli.encode(), b"generate", b"--name", b"\xff"], capture_output=True, timeout=60)
    assert result.returncode == 0, result.stderr
    assert json.loads(result.stdout)["name"] == "\ufffd"
