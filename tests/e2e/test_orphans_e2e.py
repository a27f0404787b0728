"""Real processes: the aligner process of ``animeme serve`` dies with the server, even when the
server is killed with SIGKILL; and the parent-pid watchdog ends a child on its own."""

from __future__ import annotations

import io
import os
import signal
import subprocess
import sys
import time
import wave

import pytest

from tests.e2e.conftest import REPO, Stack

pytestmark = pytest.mark.e2e


def _children(pid: int) -> dict[int, str]:
    """Child pid -> command line of every live child of ``pid`` (from /proc)."""
    out = {}
    for name in os.listdir("/proc"):
        if not name.isdigit():
            continue
        try:
            with open(f"/proc/{name}/stat") as f:
                ppid = int(f.read().rsplit(")", 1)[1].split()[1])
            if ppid == pid:
                with open(f"/proc/{name}/cmdline", "rb") as f:
                    out[int(name)] = f.read().replace(b"\0", b" ").decode(errors="replace")
        except (OSError, ValueError, IndexError):
            continue
    return out


def _alive(pid: int) -> bool:
    """Whether ``pid`` runs (a zombie, dead but not yet reaped by init, counts as gone)."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def _gone_within(pid: int, seconds: float) -> bool:
    deadline = time.monotonic() + seconds
    while _alive(pid):
        if time.monotonic() > deadline:
            return False
        time.sleep(0.05)
    return True


def _silent_wav() -> bytes:
    buf = io.BytesIO()
    with wave.open(buf, "wb") as w:
        w.setnchannels(1), w.setsampwidth(2), w.setframerate(16000)
        w.writeframes(b"\0\0" * 8000)
    return buf.getvalue()


def _descendants(pid: int) -> dict[int, str]:
    out = {}
    for child, cmd in _children(pid).items():
        out[child] = cmd
        out.update(_descendants(child))
    return out


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
@pytest.mark.parametrize("api_workers", ["1", "2"])
def test_aligner_process_dies_when_the_server_is_killed(tmp_path, builtin_dir, api_workers) -> None:
    stack = Stack(tmp_path / "var", builtin_dir, None)
    stack.data_dir.mkdir()
    try:
        stack.start_server("--workers", "0", "--api-workers", api_workers)
        with stack.client() as c:   # silence: decoded in the aligner process, refused there
            r = c.post("/v1/synthesize", files={"audio": ("line.wav", _silent_wav())})
        assert r.status_code == 422 and "SilentAudio" in r.text, r.text
        tree = _descendants(stack.server.pid)    # with 2 API workers: uvicorn's, then theirs
        aligners = [p for p, cmd in tree.items() if "spawn_main" in cmd]
        assert aligners, tree
        stack.kill_server()                      # SIGKILL: no cleanup code runs in the server
        left = [p for p in tree if not _gone_within(p, 5.0)]
        assert not left, f"{[tree[p] for p in left]} outlived the server"
    finally:
        stack.stop()
        for pid in locals().get("tree", {}):
            if _alive(pid):
                os.kill(pid, signal.SIGKILL)


WATCHED_CHILD = """
import os, sys, time
sys.path.insert(0, {repo!r})
import service.lifecycle as L
L.set_parent_death_signal = lambda *a: False   # only the watchdog is left to notice
L.WATCH_INTERVAL_S = 0.05
L.die_with_parent(os.getppid())
print("armed", flush=True)
time.sleep(60)
"""

PARENT = """
import subprocess, sys, time
child = subprocess.Popen([sys.executable, "-c", sys.argv[1]])
print(child.pid, flush=True)
time.sleep(60)
"""


def test_watchdog_ends_a_child_whose_parent_died_without_the_death_signal() -> None:
    parent = subprocess.Popen([sys.executable, "-c", PARENT, WATCHED_CHILD.format(repo=str(REPO))],
                              stdout=subprocess.PIPE, text=True)
    try:
        child = int(parent.stdout.readline())
        assert parent.stdout.readline().strip() == "armed" and _alive(child)
        parent.send_signal(signal.SIGKILL)
        parent.wait()
        assert _gone_within(child, 3.0), f"child {child} outlived its parent"
    finally:
        if parent.poll() is None:
            parent.kill()
        parent.stdout.close()
        if "child" in locals() and _alive(child):
            os.kill(child, signal.SIGKILL)
