"""Studies: one module per paper, with its parameter sets and loaders for its quoted values.

Module names start with ``p`` because a Python module name cannot start with a
digit (DESIGN.md writes ``<seed>_<topic>.py``); ``p004_parsifal`` is paper 004.

The package itself defines nothing: import a study by its module
(``from lgmodels.papers import p002_transport``). Its ``__all__`` is empty on
purpose: naming the studies there would make ``from lgmodels.papers import *``
import every paper's study at once.
"""

__all__: list[str] = []
