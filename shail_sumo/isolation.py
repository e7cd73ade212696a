"""Run work in a child process, so that a native crash (SUMO's C++ code inside libsumo) costs that
piece of work, never the caller: the result, the error message, or the signal that ended the child.

libsumo runs one simulation per process and a segmentation fault inside it ends the process without
a Python exception. Work that must survive that (one ego of a batch FCD export, one evaluation
episode) runs through :func:`run_isolated`; the parent never starts SUMO itself, so ``fork`` is safe
and cheap.
"""

from __future__ import annotations

import multiprocessing as mp
import signal
import traceback
from dataclasses import dataclass
from typing import Any, Callable, Iterable, Iterator, Sequence


@dataclass(frozen=True)
class Outcome:
    """What one isolated call gave: ``ok`` with its ``value``, or ``error`` (one line: the exception's
    message, or how the process ended)."""

    ok: bool
    value: Any = None
    error: str = ""


def describe_exit(code: int | None) -> str:
    """``"the process was killed by SIGSEGV (a crash inside SUMO)"`` for a child's exit code."""
    if code is None:
        return "the process did not end"
    if code < 0:
        try:
            name = signal.Signals(-code).name
        except ValueError:
            name = f"signal {-code}"
        hint = " (a crash inside SUMO)" if -code in (signal.SIGSEGV, signal.SIGABRT, signal.SIGBUS) else ""
        return f"the process was killed by {name}{hint}"
    return f"the process exited with code {code} without a result"


def _child(conn, fn: Callable, args: tuple) -> None:
    try:
        value = fn(*args)
    except BaseException as exc:  # noqa: BLE001 - reported to the parent, whatever it is
        conn.send(Outcome(False, error=_one_line(exc)))
    else:
        conn.send(Outcome(True, value))
    conn.close()


def _spawn(target: Callable, *args: Any):
    """A forked daemon child running ``target(send_end, *args)``; returns ``(process, receive_end)``."""
    ctx = mp.get_context("fork")
    recv, send = ctx.Pipe(duplex=False)
    proc = ctx.Process(target=target, args=(send, *args), daemon=True)
    proc.start()
    send.close()
    return proc, recv


def start_isolated(fn: Callable, *args: Any):
    """Start ``fn(*args)`` in a forked child; returns ``(process, connection)`` for :func:`finish`."""
    return _spawn(_child, fn, args)


def finish(proc, recv) -> Outcome:
    """Wait for a child of :func:`start_isolated` and return its :class:`Outcome`."""
    try:
        out = recv.recv()
    except EOFError:  # it died before sending anything
        out = None
    finally:
        recv.close()
    proc.join()
    return out if out is not None else Outcome(False, error=describe_exit(proc.exitcode))


def run_isolated(fn: Callable, *args: Any) -> Outcome:
    """``fn(*args)`` in a fresh child process: its value, its exception's message, or its death."""
    return finish(*start_isolated(fn, *args))


def map_isolated(fn: Callable, items: Sequence, jobs: int = 1) -> Iterator[tuple[Any, Outcome]]:
    """``(item, outcome)`` of ``fn(item)`` for every item, each in its own child process, at most
    ``jobs`` at a time, in the order they finish."""
    if jobs < 1:
        from shail_sumo.errors import ConfigError

        raise ConfigError(f"jobs={jobs}: run at least one child at a time")
    pending: Iterable = iter(items)
    running: dict = {}
    from multiprocessing.connection import wait

    def launch() -> bool:
        for item in pending:
            proc, recv = start_isolated(fn, item)
            running[recv] = (item, proc)
            return True
        return False

    for _ in range(jobs):
        if not launch():
            break
    while running:
        for recv in wait(list(running)):
            item, proc = running.pop(recv)
            yield item, finish(proc, recv)
            launch()


def _worker(conn, setup: Callable, items: list) -> None:
    try:
        fn = setup()
    except BaseException as exc:  # noqa: BLE001 - the parent raises it
        conn.send(("fatal", None, _one_line(exc)))
        conn.close()
        return
    for item in items:
        conn.send(("start", item, None))
        try:
            value = fn(item)
        except BaseException as exc:  # noqa: BLE001
            conn.send(("raise", item, _one_line(exc)))
            break
        conn.send(("ok", item, value))
    conn.close()


def _one_line(exc: BaseException) -> str:
    """The project's own errors by their message; others by type, message and the function raising."""
    from shail_sumo.errors import ShailSumoError

    msg = str(exc) if isinstance(exc, ShailSumoError) else \
        f"{type(exc).__name__}: {exc} ({traceback.extract_tb(exc.__traceback__)[-1].name})"
    return msg.splitlines()[0] if msg.strip() else type(exc).__name__


def run_in_worker(setup: Callable[[], Callable[[Any], Any]], items: Sequence,
                  on_result: Callable[[Any, Any], None]) -> dict[Any, str]:
    """``fn(item)`` for every item in one child process, where ``fn = setup()`` is built once (an
    environment, a model); each value goes to ``on_result(item, value)`` as it arrives. When the child
    dies (a native crash), the item it was on is failed with the reason and a fresh child takes the
    rest. Returns ``{item: reason}`` of the failed items. A Python exception in ``setup`` or ``fn`` is
    no crash: it is raised here as a :class:`~shail_sumo.sim.session.SimulationError` (its message)."""
    from shail_sumo.sim.session import SimulationError

    left = list(items)
    failed: dict[Any, str] = {}
    while left:
        proc, recv = _spawn(_worker, setup, left)
        current = None
        try:
            while True:
                try:
                    kind, item, value = recv.recv()
                except EOFError:
                    break
                if kind == "fatal":
                    raise SimulationError(value)
                if kind == "raise":
                    raise SimulationError(f"{item}: {value}")
                if kind == "start":
                    current = item
                else:
                    on_result(item, value)
                    left.remove(item)
                    current = None
        finally:
            recv.close()
            proc.join(timeout=30)
            if proc.is_alive():
                proc.kill()
                proc.join()
        if current is not None:  # it died on this item
            failed[current] = describe_exit(proc.exitcode)
            left.remove(current)
        elif left:  # ended between items without finishing: the next one is charged, so this ends
            failed[left[0]] = describe_exit(proc.exitcode)
            left.pop(0)
    return failed
