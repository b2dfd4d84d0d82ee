"""Test-session setup: a headless matplotlib and the hypothesis profiles.

Profiles (select one with ``HYPOTHESIS_PROFILE=<name>``; ``ci`` is the default):

- ``ci``: deterministic. ``derandomize=True`` draws the same examples on every
  run and every machine, ``database=None`` stores no failing example to replay
  on the next run (a stored counterexample turned every later run of an
  unchanged tree red), ``deadline=None`` because timings on a shared 2-core
  machine are not the code's property. A red CI run therefore means the tree
  changed, never the dice.
- ``fuzz``: exploratory (``make fuzz``). Fresh randomness, ten times the
  examples, failures kept in ``.hypothesis/`` (git-ignored) so they can be
  replayed and fixed locally, never in CI.
"""

import os

import matplotlib
from hypothesis import HealthCheck, settings
from hypothesis.database import DirectoryBasedExampleDatabase

matplotlib.use("Agg")

#: examples per property in CI; each property may lower it for a slow body
CI_EXAMPLES = 25

settings.register_profile("ci", derandomize=True, database=None, deadline=None,
                          max_examples=CI_EXAMPLES, print_blob=True)
settings.register_profile("fuzz", derandomize=False, deadline=None,
                          max_examples=10 * CI_EXAMPLES, print_blob=True,
                          database=DirectoryBasedExampleDatabase(".hypothesis/examples"),
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))
