"""python -m derive as a hostile user runs it: bad output folders get one line and status 2
before any work, signals end the run with one line, and two runs into one folder take
turns."""

from __future__ import annotations

import os
import signal
import subprocess
import sys

import pytest

from .conftest import REPO


def _derive(*args, **kwargs):
    return subprocess.run([sys.executable, "-m", "derive", *args], cwd=REPO,
                          capture_output=True, text=True, timeout=300, **kwargs)


def _one_line(proc, *pieces):
    lines = proc.stderr.strip().splitlines()
    assert proc.returncode == 2 and len(lines) == 1, proc.stderr
    for piece in pieces:
        assert piece in lines[0], lines[0]


def test_an_empty_out_is_refused():
    _one_line(_derive("--scene", "fig2b", "--out", ""), "--out is empty")


def test_a_pruned_scene_may_not_overwrite_the_committed_outputs():
    before = (REPO / "generated" / "vmelastic" / "__init__.py").read_bytes()
    _one_line(_derive("--scene", "fig2b", "--out", str(REPO)), "is the repository")
    _one_line(_derive("--scene", "fig2b", "--out", "."), "is the repository")
    assert (REPO / "generated" / "vmelastic" / "__init__.py").read_bytes() == before


def test_an_out_that_is_a_file_or_a_device_is_refused(tmp_path):
    afile = tmp_path / "file.txt"
    afile.write_text("mine")
    _one_line(_derive("--scene", "fig2b", "--out", str(afile)), "is not a folder")
    _one_line(_derive("--scene", "fig2b", "--out", "/dev/null"), "is not a folder")
    assert afile.read_text() == "mine"


def test_a_destination_in_the_way_is_refused_before_anything_is_written(tmp_path):
    out = tmp_path / "out"
    (out / "generated").mkdir(parents=True)
    (out / "tex").write_text("not a folder")
    _one_line(_derive("--scene", "fig2b", "--out", str(out)), "is in the way")
    assert not (out / "generated" / "vmelastic").exists()  # nothing half-written


@pytest.mark.parametrize("sig,status,word", [(signal.SIGINT, 130, "interrupted"),
                                             (signal.SIGTERM, 143, "terminated")])
def test_a_signal_ends_the_run_with_one_line_and_its_status(tmp_path, sig, status, word):
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "derive", "--scene", "fig2b", "--out",
                             str(out), "--no-cache", "--jobs", "2"], cwd=REPO,
                            stderr=subprocess.PIPE, text=True)
    # the signal comes while families are being derived: after the first one is reported
    # (a fixed delay raced with a loaded machine's start-up)
    first = proc.stderr.readline()
    assert first.startswith("derived"), first
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=120)
    err = first + err
    assert proc.returncode == status
    assert err.strip().splitlines()[-1] == f"python -m derive: {word}"
    assert "Traceback" not in err
    assert not (out / "generated").exists()  # interrupted before the commit: nothing written


def test_two_runs_into_one_folder_take_turns(tmp_path):
    out = tmp_path / "out"
    runs = [subprocess.Popen([sys.executable, "-m", "derive", "--scene", "fig2a", "--out",
                              str(out), "--jobs", "1"], cwd=REPO, stderr=subprocess.PIPE,
                             text=True, env={**os.environ, "VMELASTIC_CACHE": str(tmp_path / c)})
            for c in ("cache-a", "cache-b")]
    errors = [run.communicate(timeout=300)[1] for run in runs]
    assert [run.returncode for run in runs] == [0, 0], errors
    assert (out / "generated" / "vmelastic" / "__init__.py").is_file()
    assert not list(out.rglob("*.tmp"))


@pytest.mark.parametrize("sig,status", [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_a_signal_caught_by_library_code_still_stops_the_commit(monkeypatch, tmp_path, sig,
                                                               status):
    """The exception a signal raises lands wherever the run is; a bare except there (in a
    library) could swallow it. The run looks again before it commits."""
    import derive.__main__ as cli

    def run_swallowing(scene, out, quiet, use_cache, jobs, before_commit):
        handler = cli._interrupted if sig == signal.SIGINT else cli._terminated
        try:
            handler(sig, None)
        except BaseException:  # noqa: BLE001 - what a careless library does
            pass
        before_commit()
        raise AssertionError("the run went on to commit")

    saved = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)}
    monkeypatch.setattr(cli.pipeline, "run", run_swallowing)
    monkeypatch.setattr(cli, "_SIGNALLED", [])
    try:
        assert cli.main(["--scene", "fig2b", "--out", str(tmp_path / "out"), "--quiet"]) == status
    finally:
        for s, h in saved.items():
            signal.signal(s, h)
