"""scripts/qa.py (run by .ci/run): its verdicts flag a traceback, lost data and a partial
file, and its disk-full stand-in makes writes fail the way a full disk does."""

import errno
import importlib.util
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
_spec = importlib.util.spec_from_file_location("qa", ROOT / "scripts" / "qa.py")
qa = importlib.util.module_from_spec(_spec)
sys.modules["qa"] = qa  # dataclasses look their module up
_spec.loader.exec_module(qa)


def _ran(code=2, stderr="irb140 x: error: bad\n"):
    return qa.Ran(code, "", stderr, 0.1)


def test_a_refusal_that_changes_nothing_is_clean(tmp_path):
    (tmp_path / "report.json").write_text('{"a": 1}')
    before = qa.snapshot(tmp_path)
    verdict = qa.judge("k", "n", _ran(), tmp_path, before, {0, 2})
    assert verdict.clean, verdict.problems


def test_the_verdict_flags_tracebacks_lost_data_and_partial_files(tmp_path):
    (tmp_path / "report.json").write_text('{"a": 1}')
    (tmp_path / "gone.yaml").write_text("a: 1\n")
    before = qa.snapshot(tmp_path)
    (tmp_path / "report.json").write_text('{"a": ')  # truncated in place
    (tmp_path / "gone.yaml").unlink()
    (tmp_path / ".new.json.1234abcd.tmp").write_text("{")
    (tmp_path / "new.png").write_bytes(b"\x89PNG\r\n\x1a\n cut")
    ran = _ran(1, "Traceback (most recent call last):\n  ...\nKeyError: 'x'\n")
    verdict = qa.judge("k", "n", ran, tmp_path, before, {0, 2})
    assert verdict.traceback and verdict.data_lost and verdict.partial and not verdict.clean
    text = "\n".join(verdict.problems)
    for expected in ("report.json damaged", "gone.yaml is gone", "temporary file", "new.png"):
        assert expected in text, text


def test_a_protected_file_may_change_only_on_success(tmp_path):
    (tmp_path / "summary.json").write_text('{"steps": 1}')
    before = qa.snapshot(tmp_path)
    (tmp_path / "summary.json").write_text('{"steps": 2}')  # whole, but changed
    failed = qa.judge("k", "n", _ran(2), tmp_path, before, {0, 2}, {"summary.json"})
    assert failed.data_lost
    succeeded = qa.judge("k", "n", _ran(0, ""), tmp_path, before, {0, 2}, {"summary.json"})
    assert succeeded.clean, succeeded.problems


def test_broken_knows_each_kind_of_file(tmp_path):
    cases = {
        "a.json": (b"[1, 2]", b"[1, 2"),
        "a.csv": (b"x,y\n1,2\n", b"x,y\n1,2\n3"),
        "a.zip": (None, b"PK\x03\x04 not a zip"),
    }
    for name, (good, bad) in cases.items():
        path = tmp_path / name
        if good is not None:
            path.write_bytes(good)
            assert qa.broken(path) is None, name
        path.write_bytes(bad)
        assert qa.broken(path) is not None, name


def test_the_file_size_limit_makes_a_write_fail_like_a_full_disk(tmp_path):
    """The stand-in for a full disk where no tmpfs can be mounted: a write past the
    limit raises OSError (EFBIG) in the command instead of killing it (SIGXFSZ)."""
    code = (
        "import sys\n"
        "try:\n"
        "    open(sys.argv[1], 'wb').write(b'x' * 100000)\n"
        "except OSError as error:\n"
        "    print(error.errno)\n"
    )
    limit = qa.resource.RLIMIT_FSIZE

    def preexec():
        qa.signal.signal(qa.signal.SIGXFSZ, qa.signal.SIG_IGN)
        qa.resource.setrlimit(limit, (1000, 1000))

    result = subprocess.run(
        [sys.executable, "-c", code, str(tmp_path / "big")],
        capture_output=True,
        text=True,
        preexec_fn=preexec,
    )
    assert result.returncode == 0 and result.stdout.strip() == str(errno.EFBIG), result
    assert os.path.getsize(tmp_path / "big") <= 1000
