"""Physics laws: pure, vectorised functions of SI floats or numpy arrays.

Each docstring gives the equation and its source. Laws import numpy only and
never validate: the components that call them check their parameters once.

The package exports every law of its submodules (``from lgmodels.laws import
polytropic_pressure``); a name two submodules defined differently would be
listed in ``AMBIGUOUS`` and left to its modules (none today).
"""

from lgmodels.laws import (beam, crush, energy, gas, hydraulics, lift, regulations, rotation,
                           soil, strut, systems, tyre)
# each submodule's __all__ is the one list of its laws: star imports follow it, so a law
# added or renamed there cannot break this package's import
from lgmodels.laws.beam import *  # noqa: F401,F403
from lgmodels.laws.crush import *  # noqa: F401,F403
from lgmodels.laws.energy import *  # noqa: F401,F403
from lgmodels.laws.gas import *  # noqa: F401,F403
from lgmodels.laws.hydraulics import *  # noqa: F401,F403
from lgmodels.laws.lift import *  # noqa: F401,F403
from lgmodels.laws.regulations import *  # noqa: F401,F403
from lgmodels.laws.rotation import *  # noqa: F401,F403
from lgmodels.laws.soil import *  # noqa: F401,F403
from lgmodels.laws.strut import *  # noqa: F401,F403
from lgmodels.laws.systems import *  # noqa: F401,F403
from lgmodels.laws.tyre import *  # noqa: F401,F403

#: names two submodules define differently: not exported here (see the module docstring)
AMBIGUOUS: tuple[str, ...] = ()
for _name in AMBIGUOUS:        # bound by the star imports (the last one wins): unbind it
    globals().pop(_name, None)

__all__ = [name for module in (beam, crush, energy, gas, hydraulics, lift, regulations, rotation,
                               soil, strut, systems, tyre)
           for name in module.__all__ if name not in AMBIGUOUS]
