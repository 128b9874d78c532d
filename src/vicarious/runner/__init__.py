"""The runner: the registry of experiments, their tasks, the task store, the backends
that run them (here or on a Dask cluster), ``reproduce``, and the results on disk.

Experiments register themselves here (``register``); the runner knows none of them by
name, and loads ``vicarious.experiments`` only when asked for one it has not seen
(``runner.tasks.experiment_named``), as a worker process does.
"""
