"""python -m derive as a hostile user runs it: bad output folders get one line and status 2
before any work, signals end the run with one line, and two runs into one folder take
turns."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.conftest import REPO, cache_with_shared_variants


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


def _blocking_signals() -> None:
    """What a careless parent passes on through exec: the signals ignored and blocked."""
    for s in (signal.SIGINT, signal.SIGTERM):
        signal.signal(s, signal.SIG_IGN)
    signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT, signal.SIGTERM})


@pytest.mark.parametrize("sig,status,word,inherited", [
    (signal.SIGINT, 130, "interrupted", None), (signal.SIGTERM, 143, "terminated", None),
    (signal.SIGINT, 130, "interrupted", _blocking_signals)], ids=["int", "term", "int-blocked"])
def test_a_signal_ends_the_run_with_one_line_and_its_status(tmp_path, sig, status, word,
                                                           inherited):
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "derive", "--scene", "fig2b", "--out",
                             str(out), "--no-cache", "--jobs", "2"], cwd=REPO,
                            stderr=subprocess.PIPE, text=True, preexec_fn=inherited)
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
    """Two runs with caches of their own (each starting from the session's variants: the
    derivation is not what is tested, the turn-taking at the commit is)."""
    out = tmp_path / "out"
    caches = [cache_with_shared_variants(tmp_path / c) for c in ("cache-a", "cache-b")]
    runs = [subprocess.Popen([sys.executable, "-m", "derive", "--scene", "fig2a", "--out",
                              str(out), "--jobs", "1"], cwd=REPO, stderr=subprocess.PIPE,
                             text=True, env={**os.environ, "VMELASTIC_CACHE": str(c)})
            for c in caches]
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


def _marked(marker: str) -> list[int]:
    """The live processes whose environment carries ``marker`` (a run and its workers)."""
    found = []
    for proc in Path("/proc").iterdir():
        if proc.name.isdigit():
            try:
                environ = (proc / "environ").read_bytes()
                state = (proc / "stat").read_text().rsplit(")", 1)[1].split()[0]
            except OSError:
                continue
            if marker.encode() in environ.split(b"\0") and state != "Z":
                found.append(int(proc.name))
    return found


def _gone(marker: str, within: float = 20.0) -> list[int]:
    """The marked processes still alive after ``within`` seconds (a guard, not a timing)."""
    deadline = time.monotonic() + within
    while (alive := _marked(marker)) and time.monotonic() < deadline:
        time.sleep(0.1)
    return alive


@pytest.mark.skipif(not Path("/proc/self/environ").exists(), reason="needs /proc (Linux)")
def test_a_killed_run_leaves_no_worker_and_never_blocks_the_next(tmp_path):
    """SIGKILL of the main process only (the OOM killer, a closed terminal) at random moments
    of a multi-process cold derive: its workers end with it, and the next derive into the
    same folder does not wait for anyone."""
    import random
    import uuid

    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "derive", "--scene", "fig2b", "--out", str(out),
           "--no-cache", "--jobs", "2"]
    rng = random.Random(27)
    for attempt in range(2):
        marker = f"VMELASTIC_TEST_RUN={uuid.uuid4().hex}"
        env = {**os.environ, marker.split("=")[0]: marker.split("=")[1]}
        proc = subprocess.Popen(cmd, cwd=REPO, env=env, stderr=subprocess.PIPE, text=True)
        first = proc.stderr.readline()  # the workers exist once a family is reported
        assert first.startswith("derived"), first
        time.sleep(rng.uniform(0.0, 1.0))
        proc.kill()
        proc.wait()
        proc.stderr.close()
        assert _gone(marker) == [], f"attempt {attempt}: workers outlived their run"
    # the next run (its variants cached, its emitters in two processes) neither waits nor
    # fails
    marker = f"VMELASTIC_TEST_RUN={uuid.uuid4().hex}"
    env = {**os.environ, marker.split("=")[0]: marker.split("=")[1],
           "VMELASTIC_CACHE": str(cache_with_shared_variants(tmp_path / "cache"))}
    after = subprocess.run(cmd[:-3] + ["--jobs", "2"], cwd=REPO, env=env,
                           capture_output=True, text=True, timeout=240)
    assert after.returncode == 0, after.stderr
    assert "waiting" not in after.stderr
    assert (out / "generated" / "vmelastic" / "__init__.py").is_file()
    assert _gone(marker) == []


def test_the_lock_is_the_runs_alone_and_ends_with_it(tmp_path):
    """A run's lock is not inherited by a process it forks, and a record left by a killed
    holder is named stale, not waited on."""
    from derive.pipeline import destination

    root = tmp_path / "out"
    holder = subprocess.Popen(
        [sys.executable, "-c",
         "import os, sys, time\n"
         "from pathlib import Path\n"
         "from derive.pipeline import destination\n"
         f"with destination.locked(Path({str(root)!r})):\n"
         "    if os.fork() == 0:\n"
         "        time.sleep(120); os._exit(0)\n"  # a worker that outlives its parent
         "    print('held', flush=True); time.sleep(120)\n"],
        cwd=REPO, stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "held"
        holder.kill()
        holder.wait()
        waiter = subprocess.run(
            [sys.executable, "-c",
             "from pathlib import Path\nfrom derive.pipeline import destination\n"
             f"with destination.locked(Path({str(root)!r})):\n    print('got it')\n"],
            cwd=REPO, capture_output=True, text=True, timeout=60)
        assert waiter.stdout.strip() == "got it" and "waiting" not in waiter.stderr
    finally:
        holder.kill()
        for pid in _marked_by_lock(root):
            os.kill(pid, signal.SIGKILL)
    # a record naming a process that no longer runs: the waiter says so
    with open(root / destination.LOCK, "w") as fh:
        fh.write("999999999 12345\n")
    with destination.locked(root):
        assert (root / destination.LOCK).read_text().split()[0] == str(os.getpid())
    fd = os.open(root / destination.LOCK, os.O_RDONLY)
    try:
        assert "no longer running" in destination._describe(fd, "999999999 12345")
    finally:
        os.close(fd)


def _marked_by_lock(root) -> list[int]:
    """Processes whose command line names ``root`` (the forked child of the holder above)."""
    out = []
    for proc in Path("/proc").iterdir():
        if proc.name.isdigit() and int(proc.name) != os.getpid():
            try:
                if str(root).encode() in (proc / "cmdline").read_bytes():
                    out.append(int(proc.name))
            except OSError:
                pass
    return out


def test_an_out_that_would_write_into_the_repository_or_nowhere_is_refused(tmp_path):
    from derive.pipeline import cache, destination, scene

    link = tmp_path / "link"
    link.symlink_to(tmp_path / "missing")
    fig2b = scene.load("fig2b")
    for out, piece in ((link, "does not exist"), (REPO / "generated", "inside the repository"),
                       (REPO / "tex" / "equations", "inside the repository's tex/"),
                       (REPO / ".git", "inside the repository's .git"),
                       (cache.DEFAULT_DIR / "x", "inside the repository's cache folder")):
        with pytest.raises(destination.DestinationError, match=piece):
            destination.check(fig2b, out)
    # the command line says it in one line, before any work
    _one_line(_derive("--scene", "fig2b", "--out", str(REPO / "generated")), "inside")
    assert not (REPO / "generated" / "generated").exists()
    assert not (tmp_path / "missing").exists()


def test_an_out_through_a_missing_folder_makes_no_stray_folder(tmp_path, monkeypatch):
    from derive.pipeline import destination, scene

    monkeypatch.chdir(tmp_path)
    root = destination.check(scene.load("fig2b"), "x/../y")
    assert root == tmp_path / "y"
    with destination.locked(root):
        pass
    assert sorted(p.name for p in tmp_path.iterdir()) == ["y"]


def test_listing_into_a_pipe_closed_early_ends_quietly():
    proc = subprocess.Popen([sys.executable, "-m", "derive", "--list"], cwd=REPO,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    assert proc.stdout.readline().startswith(b"scenes:")
    proc.stdout.close()  # `| head -1`
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=60) == 0 and err == "", err


def test_an_unusable_cache_folder_gets_one_line_before_any_work(tmp_path, monkeypatch):
    from derive.pipeline import cache

    afile = tmp_path / "file"
    afile.write_text("mine")
    loop = tmp_path / "loop"
    loop.symlink_to(loop)
    locked_dir = tmp_path / "locked"
    locked_dir.mkdir()
    locked_dir.chmod(0o500)
    for value, piece in ((str(afile), "is not a folder"),
                         (str(loop / "cache"), "cannot be resolved"),
                         (str(afile / "cache"), "cannot be used"),
                         # root writes anywhere it may: /proc refuses it too
                         ("/proc/1/cache" if os.geteuid() == 0 else str(locked_dir),
                          "cannot be used"),
                         ("", "VMELASTIC_CACHE is empty"), ("  ", "VMELASTIC_CACHE is empty")):
        monkeypatch.setenv("VMELASTIC_CACHE", value)
        with pytest.raises(cache.CacheFolderError, match=piece) as info:
            cache.check_folder()
        assert len(str(info.value).splitlines()) == 1
    assert afile.read_text() == "mine" and not (REPO / "variant").exists()
    # the command line: one line and status 2, before any derivation
    proc = _derive("--scene", "fig2b", "--out", str(tmp_path / "out"), "--jobs", "2",
                   env={**os.environ, "VMELASTIC_CACHE": str(afile)})
    _one_line(proc, "VMELASTIC_CACHE", "is not a folder")
    assert afile.read_text() == "mine"


def test_a_missing_build_tool_is_found_before_any_derivation(tmp_path):
    # a ruff that cannot run (as when it is not installed) ahead of the real one
    shadow = tmp_path / "shadow" / "ruff"
    shadow.mkdir(parents=True)
    (shadow / "__init__.py").write_text("raise ImportError('No module named ruff')\n")
    env = {**os.environ, "PYTHONPATH": str(shadow.parent)}
    proc = _derive("--scene", "fig2b", "--out", str(tmp_path / "out"), "--no-cache",
                   "--jobs", "2", env=env)
    _one_line(proc, "ruff")
    assert not (tmp_path / "out" / "generated").exists()
