"""Where sweep tasks run: in this process, in a local process pool, or on Ray actors.

Every backend runs the same :meth:`~robot_nav.sweep.worker.TaskRunner.run` on the same
requests and yields the rows as tasks finish, in whatever order; a row never depends on
the backend, the worker count or the order. A worker process holds one explicit
:class:`SweepWorker` (made by the pool's initialiser, or as a Ray actor), set up once
and keeping the worlds it built for the tasks that follow.
"""

from __future__ import annotations

import ast
import concurrent.futures
import importlib
import multiprocessing
import multiprocessing.connection
import os
import signal
import sys
import threading
from collections import deque
from collections.abc import Iterator, Sequence
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path
from types import TracebackType
from typing import Any, Protocol, Self

from robot_nav.errors import ParameterError, RobotNavError
from robot_nav.records import SweepRow
from robot_nav.runtime import set_up
from robot_nav.sim.world import World
from robot_nav.sweep import BACKENDS
from robot_nav.sweep.worker import Plugin, TaskRequest, TaskRunner, registered_plugins


class Backend(Protocol):
    """Runs task requests and yields their rows as they finish."""

    name: str
    workers: int

    def run(self, requests: Sequence[TaskRequest], world: World | None = None) -> Iterator[SweepRow]:
        """Rows of ``requests`` in completion order. ``world`` (already built for these
        requests' sweep) may be used by a backend that runs in this process."""
        ...

    def start(self) -> None:
        """Start the workers ahead of the first run where the backend can (else nothing)."""
        ...

    def close(self) -> None:
        """Release the workers."""
        ...


class SweepWorker:
    """One worker process of a sweep: set up once (:func:`robot_nav.runtime.set_up`,
    before any kernel runs), with the ``plugins`` registered in the process that started
    it (:func:`~robot_nav.sweep.worker.registered_plugins`, registered here once), and
    running tasks with one runner, which keeps the worlds it built for the tasks that
    follow. A local pool's initialiser makes one per worker process
    (:func:`start_pool_worker`); on Ray each is an actor."""

    def __init__(self, plugins: tuple[Plugin, ...] = ()) -> None:
        set_up()
        self._runner = TaskRunner(plugins=plugins)

    def run(self, request: TaskRequest) -> SweepRow:
        """The row of one task (raises as :meth:`TaskRunner.run`)."""
        return self._runner.run(request)


def default_workers() -> int:
    """The number of cores this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


def _pool_context() -> multiprocessing.context.BaseContext:
    """Workers forked from a server that imported robot_nav once (fast to start, and no
    fork of this process's threads); spawned where there is no fork server."""
    if "forkserver" not in multiprocessing.get_all_start_methods():
        return multiprocessing.get_context("spawn")
    context = multiprocessing.get_context("forkserver")
    context.set_forkserver_preload(["robot_nav.sweep.worker", "robot_nav.planning.kernels"])
    return context


GUARD_ADVICE = (
    "a script that runs a sweep with workers > 1 must guard its top level with if __name__ == '__main__':"
)


def _main_module_is_unguarded() -> bool:
    """Whether the main module is a Python file that worker processes re-import (as the
    forkserver and spawn start methods do: a script by its path, a module run with
    ``-m`` by its name, but never a package's ``__main__``) and whose top level has no
    ``if __name__ == "__main__":`` block, so that each worker re-runs whatever the script
    does, a sweep included, and dies starting a pool of its own."""
    main = sys.modules.get("__main__")
    spec = getattr(main, "__spec__", None)
    if spec is not None:  # run with -m
        if spec.name == "__main__" or spec.name.endswith(".__main__"):
            return False
        path = spec.origin
    else:
        path = getattr(main, "__file__", None)
    if not path or not str(path).endswith(".py"):
        return False
    try:
        tree = ast.parse(Path(path).read_text(encoding="utf-8"))
    except (OSError, SyntaxError, ValueError):
        return False
    return not any(isinstance(node, ast.If) and _is_main_test(node.test) for node in tree.body)


def _is_main_test(test: ast.expr) -> bool:
    """Whether ``test`` is ``__name__ == "__main__"`` (either way round)."""
    if not (isinstance(test, ast.Compare) and len(test.ops) == 1 and isinstance(test.ops[0], ast.Eq)):
        return False
    sides = [test.left, test.comparators[0]]
    names = [side.id for side in sides if isinstance(side, ast.Name)]
    texts = [side.value for side in sides if isinstance(side, ast.Constant)]
    return names == ["__name__"] and texts == ["__main__"]


def broken_pool_message() -> str:
    """The one line for a process pool whose worker died before returning its task: the
    missing main-module guard when that is the cause, else a worker that was killed."""
    if _main_module_is_unguarded():
        return f"the sweep's worker processes could not start (each re-imports the script): {GUARD_ADVICE}"
    return (
        "a sweep worker process ended abruptly (killed, or out of memory?); "
        "the rows written so far are kept: run the sweep again with --resume (resume=True) for the rest"
    )


PARENT_GONE_EXIT_CODE = 70
"""The exit status of a pool worker that stopped because the process that started the
pool is gone."""

_POOL_WORKER: SweepWorker | None = None
"""The :class:`SweepWorker` of this process when it is a local pool's worker: made by
:func:`start_pool_worker`, the pool's initialiser (None in any other process)."""


def start_pool_worker(plugins: tuple[Plugin, ...] = ()) -> None:
    """The initializer of every local pool worker: it makes the process's
    :class:`SweepWorker` (which sets the process up and registers ``plugins``), leaves
    SIGINT (Ctrl-C reaches every process of the terminal's group) to the process that
    started the pool, which stops the sweep, and it exits (status
    :data:`PARENT_GONE_EXIT_CODE`) as soon as that process is gone, however it ended
    (SIGKILL included), so no worker outlives its sweep. The workers' fork server exits
    when they and the pool's process are all gone.

    The watch is a daemon thread blocked on multiprocessing's parent sentinel (a pipe
    whose other end only the pool's process holds): it costs nothing while it waits."""
    global _POOL_WORKER
    _POOL_WORKER = SweepWorker(plugins)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    parent = multiprocessing.parent_process()
    if parent is None:  # not started by multiprocessing
        return
    sentinel = parent.sentinel

    def watch() -> None:
        multiprocessing.connection.wait([sentinel])
        os._exit(PARENT_GONE_EXIT_CODE)

    threading.Thread(target=watch, name="robot_nav-parent-watch", daemon=True).start()


def _stop_workers(pool: concurrent.futures.ProcessPoolExecutor) -> None:
    """Kill the pool's worker processes (tasks still running are abandoned)."""
    terminate = getattr(pool, "terminate_workers", None)  # Python 3.14+
    if terminate is not None:
        terminate()
        return
    processes = getattr(pool, "_processes", None) or {}
    for process in list(processes.values()):
        if process.is_alive():
            process.terminate()


def run_pool_task(request: TaskRequest) -> SweepRow:
    """A local pool worker's task: the row of ``request``, run by the process's
    :class:`SweepWorker`. Raises RobotNavError in a process that no pool started with
    :func:`start_pool_worker`."""
    if _POOL_WORKER is None:
        raise RobotNavError("run_pool_task runs in a pool worker process started by start_pool_worker")
    return _POOL_WORKER.run(request)


def _started() -> None:
    """A pool worker's first task: nothing (submitting it starts the worker)."""


class _Closing:
    """``with backend:`` closes the backend at the end of the block."""

    def close(self) -> None:
        """Release the workers."""

    def __enter__(self) -> Self:
        return self

    def __exit__(
        self, kind: type[BaseException] | None, error: BaseException | None, trace: TracebackType | None
    ) -> None:
        self.close()


class LocalBackend(_Closing):
    """One worker runs in this process; more run in a pool of worker processes, each
    building a scene's world once and reusing it for every task it is given."""

    name = "local"

    def __init__(self, workers: int) -> None:
        if workers < 1:
            raise ParameterError(f"--workers must be at least 1, got {workers}")
        self.workers = workers
        self._pool: concurrent.futures.ProcessPoolExecutor | None = None
        self._futures: list[concurrent.futures.Future[Any]] = []
        """The pool's tasks of the last run, and the tasks that started its workers."""
        self._plugins: tuple[Plugin, ...] = ()
        """The plugins the pool's workers registered as they started."""
        self._runner = TaskRunner()

    def start(self) -> None:
        """Start the pool's worker processes now (a no-op with one worker, or when they
        run), so that their start overlaps this process's own preparation (a sweep's
        warm-up and world build); :meth:`run` starts them otherwise. They load the
        compiled kernels when their first task needs them: after this process's warm-up
        has compiled them, from the cache."""
        if self.workers == 1 or self._pool is not None:
            return
        pool = self._started_pool()
        self._futures = [pool.submit(_started) for _ in range(self.workers)]

    def _started_pool(self) -> concurrent.futures.ProcessPoolExecutor:
        """The pool, started with this process's plugins (started again when plugins
        were registered since its workers started)."""
        plugins = registered_plugins()
        if self._pool is not None and plugins != self._plugins:
            self.close()
        if self._pool is None:
            self._plugins = plugins
            self._pool = concurrent.futures.ProcessPoolExecutor(
                self.workers,
                mp_context=_pool_context(),
                initializer=start_pool_worker,
                initargs=(plugins,),
            )
        return self._pool

    def run(self, requests: Sequence[TaskRequest], world: World | None = None) -> Iterator[SweepRow]:
        """Rows of ``requests`` as they finish. Raises RobotNavError (one line saying what
        to do) when a worker process dies, as every worker of a script without an
        ``if __name__ == "__main__":`` guard does."""
        if self.workers == 1:
            if world is not None:
                self._runner.keep(world)
            for request in requests:
                yield self._runner.run(request)
            return
        pool = self._started_pool()
        futures = [pool.submit(run_pool_task, request) for request in requests]
        self._futures = list(futures)  # close() stops the workers while one is not done
        try:
            for future in concurrent.futures.as_completed(futures):
                yield future.result()
        except BrokenProcessPool:
            self.close()  # a broken pool takes no more tasks: the next run starts a new one
            raise RobotNavError(broken_pool_message()) from None
        finally:
            for future in futures:
                future.cancel()

    def close(self) -> None:
        """Shut the pool down: at once when a run was stopped before its last task
        finished (an interrupt: the tasks still running are abandoned, their workers
        killed), else once the workers have exited."""
        pool, self._pool = self._pool, None
        if pool is None:
            return
        if any(not future.done() for future in self._futures):
            for future in self._futures:
                future.cancel()
            _stop_workers(pool)
        self._futures = []
        pool.shutdown(cancel_futures=True)


class RayBackend(_Closing):
    """Tasks on ``workers`` Ray actors (one :class:`SweepWorker` each, one CPU each), on
    a local Ray (``workers`` CPUs) or the cluster at ``address``. Each actor builds a
    scene's world once; a finished task's actor is given the next task at once."""

    name = "ray"

    def __init__(self, workers: int, address: str | None = None) -> None:
        if workers < 1:
            raise ParameterError(f"--workers must be at least 1, got {workers}")
        try:
            self._ray = importlib.import_module("ray")
        except ImportError:
            raise RobotNavError(
                "the ray backend needs Ray: pip install -e '.[ray]' (or pip install ray)"
            ) from None
        self.workers = workers
        self._started_here = not self._ray.is_initialized()
        if self._started_here:
            if address is None:
                self._ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False)
            else:
                self._ray.init(address=address, log_to_driver=False)
        self._worker_class = self._ray.remote(num_cpus=1)(SweepWorker)
        self._actors: list[Any] = []
        self._plugins: tuple[Plugin, ...] = ()
        """The plugins the actors registered as they were made."""

    def start(self) -> None:
        """Create the actors now (a no-op when they are): Ray starts their processes while
        this process prepares; :meth:`run` creates them otherwise. A Ray with fewer CPUs
        than ``workers`` gets one actor per CPU (an actor waiting for a CPU would hold its
        tasks back). Each actor is made with this process's plugins (made again when
        plugins were registered since)."""
        plugins = registered_plugins()
        if self._actors and plugins != self._plugins:
            self._kill_actors()
        if not self._actors:
            cpus = int(self._ray.cluster_resources().get("CPU", self.workers))
            count = max(1, min(self.workers, cpus))
            self._plugins = plugins
            self._actors = [self._worker_class.remote(plugins) for _ in range(count)]

    def _kill_actors(self) -> None:
        actors, self._actors = self._actors, []
        for actor in actors:
            self._ray.kill(actor)

    def run(self, requests: Sequence[TaskRequest], world: World | None = None) -> Iterator[SweepRow]:
        """Rows of ``requests`` as they finish."""
        ray = self._ray
        self.start()
        waiting = deque(requests)
        pending: dict[Any, Any] = {}  # a task's result reference -> the actor running it

        def submit(actor: Any) -> None:
            if waiting:
                pending[actor.run.remote(waiting.popleft())] = actor

        for actor in self._actors:
            submit(actor)
        try:
            while pending:
                done, _ = ray.wait(list(pending), num_returns=1)
                submit(pending.pop(done[0]))
                try:
                    row = ray.get(done[0])
                except ray.exceptions.RayTaskError as exc:
                    if isinstance(exc.cause, RobotNavError):
                        raise exc.cause from None  # one line, as from the other backends
                    raise
                yield row
        finally:
            for ref in pending:
                ray.cancel(ref)

    def close(self) -> None:
        """Release the actors, and shut down the Ray this backend started (a cluster it
        joined keeps running)."""
        if not self._ray.is_initialized():
            self._actors = []
            return
        self._kill_actors()
        if self._started_here:
            self._ray.shutdown()


def make_backend(name: str, workers: int | None = None, address: str | None = None) -> Backend:
    """A backend by name (``local`` or ``ray``). Raises ParameterError for another name
    or a worker count below 1, RobotNavError when Ray is asked for but not installed."""
    count = default_workers() if workers is None else workers
    if name == "local":
        if address is not None:
            raise ParameterError("--ray-address applies to --backend ray only")
        return LocalBackend(count)
    if name == "ray":
        return RayBackend(count, address)
    raise ParameterError(f"unknown backend {name!r}; choose one of {', '.join(BACKENDS)}")
