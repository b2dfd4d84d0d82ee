"""nbval over the notebooks: their Dask sweeps share one local cluster, as in ``lgmodels reproduce``.

The cluster starts in pytest's main process before the xdist workers (and the kernels
they start) inherit ``$LGMODELS_DASK_SCHEDULER``; without it each notebook's kernel
started a cluster of its own (two workers importing the library, about 2.5 s each).
Nothing is started when the variable is already set.
"""

import contextlib
import os

from lgmodels.reproduce import paper_modules, studies
from lgmodels.sweep import SCHEDULER_ENV, shared_cluster

_cluster = contextlib.ExitStack()


def pytest_configure(config):
    if hasattr(config, "workerinput") or os.environ.get(SCHEDULER_ENV):
        return                       # an xdist worker, or a scheduler given from outside
    address = _cluster.enter_context(shared_cluster(modules=paper_modules(studies())))
    os.environ[SCHEDULER_ENV] = address
    _cluster.callback(os.environ.pop, SCHEDULER_ENV, None)


def pytest_unconfigure(config):
    _cluster.close()
