"""Where tasks run: in this process, in joblib worker processes, or on a Dask cluster.

Every backend yields ``(job, record, seconds)`` as tasks finish, in any order; the
caller stores each at once. Results never depend on the order (each task seeds itself).
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from typing import Any

from joblib import Parallel, delayed

from vicarious.errors import ConfigError
from vicarious.runner.tasks import Job, execute

__all__ = ["BACKENDS", "CONNECT_TIMEOUT_S", "check_backend", "run_dask", "run_jobs", "run_local"]

#: Seconds to wait for a Dask scheduler before giving up (our choice: fail fast).
CONNECT_TIMEOUT_S = 5.0

Finished = tuple[Job, dict[str, Any], float]


def run_local(jobs: Sequence[Job], n_jobs: int) -> Iterator[Finished]:
    """Run ``jobs`` here (``n_jobs`` = 1) or in ``n_jobs`` joblib (loky) worker processes."""
    if n_jobs == 1:
        for job in jobs:
            yield execute(job)
        return
    parallel = Parallel(n_jobs=n_jobs, return_as="generator_unordered", batch_size=1)
    yield from parallel(delayed(execute)(job) for job in jobs)


def run_dask(jobs: Sequence[Job], n_jobs: int, scheduler: str | None) -> Iterator[Finished]:
    """Run ``jobs`` on the Dask cluster at ``scheduler``, or on a new loopback LocalCluster.

    The LocalCluster has ``n_jobs`` single-threaded workers: in this process (threads)
    for one worker, in worker processes for more.

    Raises:
        ConfigError: if Dask is not installed or the scheduler cannot be reached in time.
    """
    try:
        # Dask is an optional extra (``pip install vicarious[dask]``): import it on use.
        import distributed  # noqa: PLC0415
    except ImportError as exc:
        raise ConfigError(
            "--backend dask needs Dask distributed: pip install 'vicarious[dask]'"
        ) from exc
    dist: Any = distributed  # untyped library
    cluster: Any = None
    try:
        if scheduler is None:
            cluster = dist.LocalCluster(
                n_workers=n_jobs,
                threads_per_worker=1,
                processes=n_jobs > 1,
                host="127.0.0.1",
                protocol="tcp://",
                scheduler_port=0,
                dashboard_address=None,
            )
            address = cluster.scheduler_address
        else:
            address = scheduler
        try:
            client: Any = dist.Client(address, timeout=CONNECT_TIMEOUT_S)
        except (OSError, TimeoutError) as exc:
            raise ConfigError(
                f"cannot reach the Dask scheduler at {address} within "
                f"{CONNECT_TIMEOUT_S:g} s (is `dask scheduler` running there?): {exc}"
            ) from exc
        try:
            futures = [client.submit(execute, job, pure=False) for job in jobs]
            for future in dist.as_completed(futures):
                yield future.result()
        finally:
            client.close()
    finally:
        if cluster is not None:
            cluster.close()


def run_jobs(
    jobs: Sequence[Job], backend: str, n_jobs: int, scheduler: str | None
) -> Iterator[Finished]:
    """Run ``jobs`` on ``backend`` (``local`` or ``dask``).

    Raises:
        ConfigError: as ``check_backend``.
    """
    check_backend(backend, n_jobs, scheduler)
    if backend == "local":
        return run_local(jobs, n_jobs)
    return run_dask(jobs, n_jobs, scheduler)


def check_backend(backend: str, n_jobs: int, scheduler: str | None) -> None:
    """Refuse settings no backend can run, before anything is started or written.

    Raises:
        ConfigError: for an unknown backend, ``n_jobs`` < 1, or a scheduler with ``local``.
    """
    if n_jobs < 1:
        raise ConfigError(f"--jobs must be ≥ 1, got {n_jobs}")
    if backend not in BACKENDS:
        raise ConfigError(f"unknown backend {backend!r} (known: {', '.join(BACKENDS)})")
    if backend == "local" and scheduler is not None:
        raise ConfigError("--scheduler needs --backend dask")


#: The backends by name.
BACKENDS = ("local", "dask")
