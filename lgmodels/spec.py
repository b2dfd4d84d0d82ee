"""Drop-test specifications in TOML: ``lgmodels drop SPEC.toml``.

A value is a number in SI or a string ``"<number> <unit>"`` in any unit pint
reads (``"18 in"``, ``"170 bar"``, ``"2500 N s/m"``, ``"56 lbf/in"``); its
dimension is checked against the key's (:data:`SCHEMA`). Every missing,
unknown, ill-typed or out-of-range entry raises :class:`SpecError` naming the
spec's own key (``[strut] orifice_area``), never a component's internal field.

Both styles (explicit ``mass_sprung`` or the equivalent reduced mass from
``aircraft_mass``) go through one validated path, :func:`parse`, which returns
a :class:`DropSpec`; nothing is simulated until :meth:`DropSpec.run`.

Sections: ``[drop]`` (masses or an equivalent mass, sink speed or a drop
height, lift), ``[strut]`` (``type = "linear"``, ``"single"`` or
``"two-stage"``), ``[tyre]``. See ``data/examples/*.toml``.
"""

from __future__ import annotations

import math
import re
import tomllib
from dataclasses import dataclass
from pathlib import Path

from lgmodels import units as u
from lgmodels.components import GasSpring, LinearStrut, OleoStrut, Orifice, Tyre, TwoStageGasSpring
from lgmodels.laws.energy import sink_speed_from_height
from lgmodels.components.lift import Lift
from lgmodels.sim.drop import DropTest
from lgmodels.validation import require_in_range

__all__ = ["SpecError", "SCHEMA", "REQUIRED_STRUT", "DROP_LIMITS", "EQUIVALENT_LIFT_MAX",
           "quantity", "DropSpec", "parse", "load", "run_spec"]


class SpecError(ValueError):
    """A drop-test specification that cannot be used; the message names the key."""


#: expected SI unit of every key, per section ("1" = dimensionless); None: a string choice
SCHEMA = {
    "drop": {"mass_sprung": "kg", "mass_unsprung": "kg", "aircraft_mass": "kg",
             "sink_speed": "m/s", "drop_height": "m", "lift_ratio": "1",
             "lift_dump_ratio": "1", "lift_dump_delay": "s", "lift_dump_time": "s",
             "duration": "s", "name": None},
    "strut": {"type": None, "stroke_max": "m", "stiffness": "N/m", "damping": "N s/m",
              "preload": "N", "p0": "Pa", "v0": "m^3", "p_low0": "Pa", "v_low0": "m^3",
              "p_high0": "Pa", "v_high0": "m^3", "area": "m^2", "n": "1",
              "orifice_area": "m^2", "orifice_area_recoil": "m^2",
              "discharge_coefficient": "1", "recoil_area": "m^2",
              "recoil_orifice_compression": "m^2", "recoil_orifice_recoil": "m^2",
              "oil_density": "kg/m^3", "seal_friction": "N"},
    "tyre": {"rated_load": "N", "rated_deflection": "m", "exponent": "1", "count": "1",
             "max_deflection": "m", "stiffness": "N/m"},
}
REQUIRED_STRUT = {"linear": ("stiffness", "damping"),
                  "single": ("p0", "v0", "area", "orifice_area"),
                  "two-stage": ("p_low0", "v_low0", "p_high0", "v_high0", "area", "orifice_area")}

#: plausible range of the [drop] keys, (low, high, low_open): outside it the input is no
#: landing gear (10 g to 10,000 t; sink speeds up to a crash's 30 m/s) and the drop's
#: integration would only fail later with a message about its own step size
DROP_LIMITS = {
    "mass_sprung": (0.01, 1e7, False), "mass_unsprung": (0.01, 1e7, False),
    "aircraft_mass": (0.01, 1e7, False), "sink_speed": (0.0, 30.0, True),
    "drop_height": (0.0, 45.0, True), "lift_ratio": (0.0, 1.5, False),
    "lift_dump_ratio": (0.0, 1.5, False), "lift_dump_delay": (0.0, 60.0, False),
    "lift_dump_time": (0.0, 60.0, True), "duration": (0.0, 60.0, True),
}
#: the equivalent reduced mass W (h + (1 - L/W) d)/(h + d) assumes lift no larger than weight
EQUIVALENT_LIFT_MAX = 1.0

#: component field -> spec key, so that a component's own check speaks the spec's language
_NAMES = {
    "orifice": {"area_compression": "orifice_area", "area_recoil": "orifice_area_recoil"},
    "recoil_orifice": {"area_compression": "recoil_orifice_compression",
                       "area_recoil": "recoil_orifice_recoil"},
    "oleo": {"area_recoil": "recoil_area", "area_inner": "area"},
    "lift": {"ratio": "lift_ratio", "dump_ratio": "lift_dump_ratio",
             "dump_delay": "lift_dump_delay", "dump_time": "lift_dump_time"},
}


def quantity(section: str, key: str, value) -> float:
    """A spec value in SI: a number, or ``"<number> <unit>"`` of the key's dimension.

    Parameters
    ----------
    section : str, the spec's section (``"strut"``); key : str, the key in it
    value : float [``SCHEMA``] a number in the key's SI unit (``SCHEMA[section][key]``),
        or a str ``"<number> <unit>"``
    """
    expected = SCHEMA[section][key]
    where = f"[{section}] {key}"
    if isinstance(value, bool) or not isinstance(value, (int, float, str)):
        raise SpecError(f"{where} = {value!r}: expected a number in {expected}")
    if isinstance(value, str):
        try:
            out = u.parse_quantity(value, expected)
        except ValueError as exc:
            raise SpecError(f"{where} = {exc}") from None
    else:
        out = float(value)
    if not math.isfinite(out):
        raise SpecError(f"{where} = {value!r}: must be finite ({expected})")
    return out


def _section(doc: dict, name: str, required: bool = True) -> dict:
    sec = doc.get(name)
    if sec is None:
        if required:
            raise SpecError(f"missing section [{name}]")
        return {}
    if not isinstance(sec, dict):
        raise SpecError(f"[{name}] must be a table")
    unknown = sorted(set(sec) - set(SCHEMA[name]))
    if unknown:
        raise SpecError(f"[{name}] unknown key(s) {', '.join(unknown)}; known: "
                        f"{', '.join(sorted(SCHEMA[name]))}")
    return sec


def _values(sec: dict, name: str) -> dict:
    return {k: quantity(name, k, v) for k, v in sec.items() if SCHEMA[name][k] is not None}


def _need(values: dict, section: str, keys) -> None:
    for k in keys:
        if k not in values:
            raise SpecError(f"[{section}] {k} is missing (expected {SCHEMA[section][k]})")


def _spec_message(message: str, section: str, names: dict) -> str:
    """A component's message with its field names replaced by the spec's keys."""
    keys = {**{k: k for k in SCHEMA[section]}, **names}
    for field in sorted(keys, key=len, reverse=True):
        message = re.sub(rf"(?<![\w\[\]] )(?<![\w]){re.escape(field)} = ",
                         f"[{section}] {keys[field]} = ", message, count=1)
    return message


def _build(section: str, names: dict, factory, *args, **kw):
    """``factory(*args, **kw)``; its ``ValueError`` becomes a :class:`SpecError` in spec keys."""
    try:
        return factory(*args, **kw)
    except SpecError:
        raise
    except ValueError as exc:
        raise SpecError(_spec_message(str(exc), section, names)) from None


def _smaller(values: dict, small: str, large: str) -> None:
    """An orifice must be smaller than the area that drives oil through it."""
    if small in values and large in values and values[small] >= values[large]:
        raise SpecError(f"[strut] {small} = {values[small]!r} [m^2] must be smaller than "
                        f"{large} = {values[large]!r} [m^2]")


def _strut(sec: dict):
    kind = sec.get("type")
    if kind not in REQUIRED_STRUT:
        raise SpecError(f"[strut] type = {kind!r}: expected one of {', '.join(REQUIRED_STRUT)}")
    v = _values(sec, "strut")
    _need(v, "strut", ("stroke_max",) + REQUIRED_STRUT[kind])
    if kind == "linear":
        return _build("strut", {}, LinearStrut, v["stiffness"], v["damping"], v["stroke_max"],
                      v.get("preload", 0.0), seal_friction=v.get("seal_friction", 0.0))
    for small in ("orifice_area", "orifice_area_recoil"):
        _smaller(v, small, "area")
    _smaller(v, "recoil_area", "area")
    for small in ("recoil_orifice_compression", "recoil_orifice_recoil"):
        _smaller(v, small, "recoil_area")
    n = v.get("n", 1.3)
    if kind == "single":
        gas = _build("strut", {}, GasSpring, v["p0"], v["v0"], v["area"], n)
    else:
        gas = _build("strut", {}, TwoStageGasSpring, v["p_low0"], v["v_low0"], v["p_high0"],
                     v["v_high0"], v["area"], n)
    cd = v.get("discharge_coefficient", 0.7)
    main = _build("strut", _NAMES["orifice"], Orifice, v["orifice_area"],
                  v.get("orifice_area_recoil"), cd)
    recoil = None
    if v.get("recoil_area", 0.0) > 0:
        _need(v, "strut", ("recoil_orifice_compression", "recoil_orifice_recoil"))
        recoil = _build("strut", _NAMES["recoil_orifice"], Orifice,
                        v["recoil_orifice_compression"], v["recoil_orifice_recoil"], cd)
    return _build("strut", _NAMES["oleo"], OleoStrut, gas=gas, area_inner=gas.area,
                  main_orifice=main, stroke_max=v["stroke_max"],
                  area_recoil=v.get("recoil_area", 0.0), recoil_orifice=recoil,
                  oil_density=v.get("oil_density", 850.0),
                  seal_friction=v.get("seal_friction", 0.0))


def _tyre(sec: dict) -> Tyre:
    v = _values(sec, "tyre")
    count = v.get("count", 1.0)
    if count != int(count) or count < 1:
        raise SpecError(f"[tyre] count = {count!r}: expected a whole number >= 1")
    if "stiffness" in v:
        if "rated_load" in v or "rated_deflection" in v:
            raise SpecError("[tyre] give stiffness (linear) or rated_load and rated_deflection, "
                            "not both")
        return _build("tyre", {}, Tyre.linear, v["stiffness"], int(count),
                      max_deflection=v.get("max_deflection"))
    _need(v, "tyre", ("rated_load", "rated_deflection"))
    return _build("tyre", {}, Tyre, v["rated_load"], v["rated_deflection"],
                  v.get("exponent", 1.0), int(count), v.get("max_deflection"))


def _check_drop(d: dict) -> None:
    for key, value in d.items():
        low, high, low_open = DROP_LIMITS[key]
        _build("drop", {}, require_in_range, key, value, SCHEMA["drop"][key], low, high,
               low_open=low_open)


@dataclass(frozen=True)
class DropSpec:
    """A validated drop: the test to run, or the equivalent-mass inputs to solve for it.

    ``test`` is the :class:`DropTest` of an explicit-mass spec; an equivalent-mass
    spec (``aircraft_mass``) keeps ``equivalent`` (the keyword arguments of
    :meth:`DropTest.with_equivalent_mass`) and ``test`` is ``None``.

    Attributes
    ----------
    name : str, the spec's ``[drop] name``
    test : DropTest, or None for an equivalent-mass spec
    equivalent : dict [``SCHEMA``] keyword arguments of ``with_equivalent_mass`` in SI, or None
    """

    name: str
    test: DropTest | None
    equivalent: dict | None = None

    def run(self):
        """Simulate the drop; returns the :class:`~lgmodels.sim.drop.DropResult`.

        Raises
        ------
        SpecError  if the equivalent reduced mass has no self-consistent solution
                   (the message names the spec keys that decide it)
        """
        if self.test is not None:
            return self.test.run()
        try:
            return DropTest.with_equivalent_mass(**self.equivalent)
        except ValueError as exc:
            raise SpecError(f"[drop] aircraft_mass, mass_unsprung, lift_ratio, sink_speed and "
                            f"[strut] stroke_max give no equivalent drop mass: {exc}") from None


def parse(text: str) -> DropSpec:
    """A spec's TOML text -> a validated :class:`DropSpec` (nothing simulated yet).

    Parameters
    ----------
    text : str, the TOML text

    Raises
    ------
    SpecError  for any problem of the spec
    """
    try:
        doc = tomllib.loads(text)
    except (tomllib.TOMLDecodeError, TypeError, ValueError) as exc:
        raise SpecError(f"not valid TOML: {exc}") from None
    unknown = sorted(set(doc) - set(SCHEMA))
    if unknown:
        raise SpecError(f"unknown section(s) {', '.join(unknown)}; known: {', '.join(SCHEMA)}")
    drop = _section(doc, "drop")
    name = drop.get("name", "drop")
    if not isinstance(name, str):
        raise SpecError(f"[drop] name = {name!r}: expected a string")
    d = _values(drop, "drop")
    _check_drop(d)
    strut = _strut(_section(doc, "strut"))
    tyre = _tyre(_section(doc, "tyre"))
    if ("sink_speed" in d) == ("drop_height" in d):
        raise SpecError("[drop] give exactly one of sink_speed (m/s) or drop_height (m)")
    sink = d["sink_speed"] if "sink_speed" in d else sink_speed_from_height(d["drop_height"],
                                                                              u.g0)
    _build("drop", {"sink_speed": "sink_speed" if "sink_speed" in d else "drop_height"},
           require_in_range, "sink_speed", sink, "m/s", 0.0, 30.0, low_open=True)
    _need(d, "drop", ("mass_unsprung",))
    duration = d.get("duration", 0.8)
    if "aircraft_mass" in d:
        extra = sorted({"mass_sprung", "lift_dump_ratio", "lift_dump_delay", "lift_dump_time"}
                       & set(d))
        if extra:
            raise SpecError(f"[drop] {', '.join(extra)}: not used with aircraft_mass (the "
                            "equivalent reduced mass); give mass_sprung instead")
        ratio = d.get("lift_ratio", 1.0)
        _build("drop", {}, require_in_range, "lift_ratio", ratio, "1", 0.0,
               EQUIVALENT_LIFT_MAX)
        if d["aircraft_mass"] <= d["mass_unsprung"]:
            raise SpecError(f"[drop] aircraft_mass = {d['aircraft_mass']!r} [kg] must exceed "
                            f"mass_unsprung = {d['mass_unsprung']!r} [kg]")
        return DropSpec(name, None, dict(strut=strut, tyre=tyre,
                                         aircraft_mass=d["aircraft_mass"],
                                         mass_unsprung=d["mass_unsprung"], sink_speed=sink,
                                         lift_ratio=ratio, duration=duration))
    _need(d, "drop", ("mass_sprung",))
    lift = _build("drop", _NAMES["lift"], Lift, d.get("lift_ratio", 0.0),
                  d.get("lift_dump_ratio"), d.get("lift_dump_delay", 0.0),
                  d.get("lift_dump_time", 0.5))
    test = _build("drop", {}, DropTest, strut, tyre, d["mass_sprung"], d["mass_unsprung"],
                  sink, lift=lift, duration=duration)
    return DropSpec(name, test)


def load(path) -> DropSpec:
    """Read and validate the spec at ``path`` (nothing simulated yet).

    Parameters
    ----------
    path : Path or str, a TOML drop spec
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise SpecError(f"cannot read {path}: {exc.strerror}") from None
    except UnicodeDecodeError:
        raise SpecError(f"{path} is not UTF-8 text") from None
    return parse(text)


def run_spec(path) -> tuple[str, object]:
    """Load ``path`` and run its drop; returns ``(name, DropResult)``.

    Parameters
    ----------
    path : Path or str, a TOML drop spec
    """
    spec = load(path)
    return spec.name, spec.run()
