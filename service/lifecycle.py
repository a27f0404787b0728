"""Child processes that die with their parent: no orphaned aligner or worker process.

A process the API starts (the aligner pool's process, an embedded ``animeme worker``, uvicorn's
worker processes with ``--api-workers`` > 1) must not
outlive the API process when that is killed with SIGKILL (no cleanup code runs then). On Linux
the kernel sends the child a signal when its parent dies (``prctl(PR_SET_PDEATHSIG)``); as a
fallback (another platform, or the signal not armed) a watchdog thread in the child exits when
its parent process id changes (the child was re-parented).
"""

from __future__ import annotations

import ctypes
import os
import signal
import sys
import threading
import time

PR_SET_PDEATHSIG = 1
WATCH_INTERVAL_S = 0.5
# ``animeme serve`` sets this to its pid: an API process whose parent it is (a uvicorn worker,
# with ``--api-workers`` > 1) ends with it (``service.app.app_factory``).
SERVE_PID_ENV = "ANIMEME_SERVE_PID"


def set_parent_death_signal(sig: int = signal.SIGTERM) -> bool:
    """Ask the kernel to send ``sig`` to this process when its parent dies (Linux only).

    Returns whether it was armed. The signal is kept across ``exec``, so this also serves as a
    ``preexec_fn``.
    """
    if not sys.platform.startswith("linux"):
        return False
    try:
        return ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, int(sig), 0, 0, 0) == 0
    except (OSError, AttributeError):
        return False


def die_with_parent(parent_pid: int) -> None:
    """Process-pool initializer: end this process when process ``parent_pid`` ends.

    Arms the parent-death signal, exits at once if the parent is already gone (it died before
    the signal was armed), and starts the watchdog thread.
    """
    set_parent_death_signal()
    if os.getppid() != parent_pid:
        os._exit(1)
    threading.Thread(target=_watch, args=(parent_pid,), name="parent-watchdog",
                     daemon=True).start()


def _watch(parent_pid: int) -> None:
    while os.getppid() == parent_pid:
        time.sleep(WATCH_INTERVAL_S)
    os._exit(1)
