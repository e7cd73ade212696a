"""The process of one sweep task's command: ``python -m shail_sumo.training.sweep.child PARENT_PID
MODULE ARGS...`` runs ``python -m MODULE ARGS...`` (a task: ``shail_sumo.cli train ...``, the ordinary
``shail-sumo train ...``) in a process that is killed when its parent (the Ray worker) dies, and
whose forked children (``SubprocVecEnv`` workers, evaluation workers) are killed when it dies:
orphans of a killed training would otherwise live on, each holding the others' pipes open (Linux;
elsewhere nothing is set up). Nothing imports this module; :mod:`.tasks` names it on the command line.
"""

from __future__ import annotations

import os
import runpy
import sys
from typing import Sequence


def tie_to_parent(parent: int) -> bool:
    """Tie this process, and every process it forks, to its parent ``parent`` (Linux); False when
    ``parent`` has died already."""
    if sys.platform.startswith("linux"):
        import ctypes
        import signal

        prctl = ctypes.CDLL(None, use_errno=True).prctl
        forking = {"pid": os.getpid()}

        def die_with_parent() -> None:
            prctl(1, int(signal.SIGKILL))  # PR_SET_PDEATHSIG

        def before_fork() -> None:
            forking["pid"] = os.getpid()

        def in_child() -> None:
            die_with_parent()
            if os.getppid() != forking["pid"]:  # the parent died before prctl
                os._exit(1)

        die_with_parent()
        os.register_at_fork(before=before_fork, after_in_child=in_child)
        if os.getppid() != parent:
            return False
    return True


def main(argv: Sequence[str]) -> int:
    """``PARENT_PID MODULE ARGS...``: run ``MODULE`` as ``__main__`` with ``ARGS``, tied to ``PARENT_PID``;
    its exit status is the process's (1 when the parent has died already)."""
    if len(argv) < 2:
        print("usage: python -m shail_sumo.training.sweep.child PARENT_PID MODULE [ARGS...] (a sweep task's "
              "child process; run 'shail-sumo sweep')", file=sys.stderr)
        return 2
    parent, module, args = int(argv[0]), argv[1], list(argv[2:])
    if not tie_to_parent(parent):
        return 1
    sys.argv = [module, *args]
    runpy.run_module(module, run_name="__main__", alter_sys=True)
    return 0


if __name__ == "__main__":  # pragma: no cover - the child process of a task
    sys.exit(main(sys.argv[1:]))
