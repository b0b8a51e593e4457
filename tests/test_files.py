"""Atomic writes (issue 25, item 1): a full disk, an error or a Ctrl-C mid-write leaves
the previous file byte for byte and no temporary file; the error names the file."""

import errno
import json
import os
import pickle
import subprocess
import uuid

import pytest
import yaml

from irb140_env.cli import main
from irb140_env.files import (
    WriteError,
    copy_file,
    is_temp_file,
    replace_atomically,
    save_figure,
    write_json,
    write_text,
)

NO_SPACE = os.strerror(errno.ENOSPC)  # "No space left on device"


def _figure():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(3, 2))
    ax.plot([0, 1, 2], [0, 1, 4])
    return fig


def _write(kind: str, path):
    """The project's three kinds of writer: JSON, YAML (as text) and a figure."""
    if kind == "json":
        return write_json(path, {"new": list(range(1000))})
    if kind == "yaml":
        return write_text(path, yaml.safe_dump({"new": list(range(1000))}))
    import matplotlib.pyplot as plt

    fig = _figure()
    try:
        return save_figure(fig, path, dpi=50)
    finally:
        plt.close(fig)


SUFFIX = {"json": "report.json", "yaml": "config.yaml", "figure": "curve.png"}


def _listing(folder):
    return sorted(p.name for p in folder.iterdir())


@pytest.fixture
def full_disk(tmp_path):
    """A tiny tmpfs holding `previous` files and filled to the last byte (root only)."""
    mount = tmp_path / "disk"
    mount.mkdir()
    result = subprocess.run(
        ["mount", "-t", "tmpfs", "-o", "size=256k", "tmpfs", str(mount)], capture_output=True
    )
    if result.returncode != 0:
        pytest.skip("cannot mount a tmpfs here (needs root)")
    try:
        for name in SUFFIX.values():
            (mount / name).write_bytes(b"previous " + name.encode())
        with open(mount / "filler", "wb", buffering=0) as filler:
            with pytest.raises(OSError) as full:
                while True:
                    filler.write(b"\0" * 4096)
            assert full.value.errno == errno.ENOSPC
        yield mount
    finally:
        subprocess.run(["umount", "-l", str(mount)], check=False)


@pytest.mark.parametrize("kind", ["json", "yaml", "figure"])
def test_a_full_disk_keeps_the_previous_file_and_leaves_no_temp(full_disk, kind):
    path = full_disk / SUFFIX[kind]
    before = _listing(full_disk)
    with pytest.raises(WriteError) as error:
        _write(kind, path)
    assert str(error.value) == f"cannot write {path}: {NO_SPACE}"
    assert error.value.errno == errno.ENOSPC
    assert path.read_bytes() == b"previous " + SUFFIX[kind].encode()
    assert _listing(full_disk) == before


@pytest.fixture
def failing_fsync(monkeypatch):
    """fsync reports a full disk (where a real one usually shows it: delayed allocation
    lets the writes succeed into the page cache)."""

    def fsync(fd):
        raise OSError(errno.ENOSPC, NO_SPACE)

    monkeypatch.setattr(os, "fsync", fsync)


@pytest.mark.parametrize("kind", ["json", "yaml", "figure"])
def test_a_failed_fsync_keeps_the_previous_file_and_leaves_no_temp(tmp_path, failing_fsync, kind):
    path = tmp_path / SUFFIX[kind]
    path.write_bytes(b"previous")
    with pytest.raises(OSError, match=f"^cannot write {path}: {NO_SPACE}$"):
        _write(kind, path)
    assert path.read_bytes() == b"previous"
    assert _listing(tmp_path) == [path.name]


def test_a_file_not_there_before_is_not_there_after(tmp_path, failing_fsync):
    with pytest.raises(WriteError):
        write_json(tmp_path / "new.json", {})
    assert _listing(tmp_path) == []


def test_a_ctrl_c_mid_write_leaves_the_previous_file(tmp_path):
    path = tmp_path / "model.zip"
    path.write_bytes(b"previous")

    def write(file):
        file.write(b"half of it")
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        replace_atomically(path, write)
    assert path.read_bytes() == b"previous"
    assert _listing(tmp_path) == ["model.zip"]


def test_an_unserialisable_value_leaves_no_trace(tmp_path):
    path = tmp_path / "report.json"
    path.write_text("{}")
    with pytest.raises(TypeError):
        write_json(path, {"x": object()})
    assert path.read_text() == "{}" and _listing(tmp_path) == ["report.json"]


def test_writes_replace_the_content_with_the_umask_permissions(tmp_path):
    path = tmp_path / "summary.json"
    path.write_text("old, and longer than the new content")
    write_json(path, {"a": 1})
    assert json.loads(path.read_text()) == {"a": 1}
    umask = os.umask(0)
    os.umask(umask)
    assert path.stat().st_mode & 0o777 == 0o666 & ~umask  # readable as any file


def test_a_figure_is_written_in_its_suffix_format(tmp_path):
    import matplotlib.pyplot as plt

    fig = _figure()
    save_figure(fig, tmp_path / "a.png")
    save_figure(fig, tmp_path / "a.svg")
    plt.close(fig)
    assert (tmp_path / "a.png").read_bytes().startswith(b"\x89PNG")
    assert b"<svg" in (tmp_path / "a.svg").read_bytes()


def test_a_missing_folder_or_source_is_named(tmp_path):
    target = tmp_path / "nowhere" / "x.json"
    with pytest.raises(WriteError, match=f"cannot write {target}: No such file"):
        write_json(target, {})
    with pytest.raises(FileNotFoundError) as error:
        copy_file(tmp_path / "missing.zip", tmp_path / "copy.zip")
    assert error.value.filename == str(tmp_path / "missing.zip")
    assert _listing(tmp_path) == []


def test_write_error_pickles_and_temp_names_are_recognised():
    error = pickle.loads(pickle.dumps(WriteError("/a/b.json", errno.ENOSPC, NO_SPACE)))
    assert isinstance(error, WriteError) and str(error) == f"cannot write /a/b.json: {NO_SPACE}"
    assert is_temp_file(f".model.zip.{uuid.uuid4().hex[:8]}.tmp")
    assert is_temp_file(".rl_model_8_steps.zip.tmp") and not is_temp_file("notes.tmp")


def test_cli_a_failed_write_exits_2_with_one_line_naming_the_file(
    tmp_path, monkeypatch, capsys, failing_fsync
):
    figs = tmp_path / "figs"
    figs.mkdir()
    monkeypatch.chdir(tmp_path)
    code = main(["plan", "--plot", "figs"])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2
    assert len(err) == 1
    assert err[0].startswith(f"irb140 plan: error: cannot write figs{os.sep}")
    assert err[0].endswith(f".png: {NO_SPACE}")
    assert _listing(figs) == []


def test_cli_evaluate_json_on_a_full_disk_keeps_the_previous_report(
    tmp_path, monkeypatch, capsys, failing_fsync
):
    pytest.importorskip("stable_baselines3")
    monkeypatch.chdir(tmp_path)
    (tmp_path / "r.json").write_text('{"previous": true}')
    argv = ["evaluate", "--policy", "orbital", "--episodes", "1", "--laps", "1", "--no-progress"]
    argv += ["--json", "r.json"]
    code = main(argv)
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2
    assert err == [f"irb140 evaluate: error: cannot write r.json: {NO_SPACE}"]
    assert (tmp_path / "r.json").read_text() == '{"previous": true}'
    assert _listing(tmp_path) == ["r.json"]
