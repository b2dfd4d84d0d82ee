"""Drop-test specifications in TOML: ``lgmodels drop SPEC.toml``.

A value is a number in SI or a string ``"<number> <unit>"`` with a unit of
:mod:`lgmodels.units` of the right kind (``"18 in"``, ``"170 bar"``). Every
missing, unknown, ill-typed or out-of-range entry raises :class:`SpecError`
naming the key and the expected unit; nothing else escapes the loader.

Sections: ``[drop]`` (masses or an equivalent mass, sink speed or a drop
height, lift), ``[strut]`` (``type = "linear"``, ``"single"`` or
``"two-stage"``), ``[tyre]``. See ``data/examples/*.toml``.
"""

from __future__ import annotations

import math
import tomllib
from pathlib import Path

from lgmodels import units as u
from lgmodels.components import GasSpring, LinearStrut, OleoStrut, Orifice, Tyre, TwoStageGasSpring
from lgmodels.laws.energy import sink_speed_from_height
from lgmodels.components.lift import Lift
from lgmodels.sim.drop import DropTest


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


def quantity(section: str, key: str, value) -> float:
    """A spec value in SI: a number, or ``"<number> <unit>"`` of the expected kind."""
    expected = SCHEMA[section][key]
    where = f"[{section}] {key}"
    if isinstance(value, bool):
        raise SpecError(f"{where} = {value!r}: expected a number in {expected}")
    if isinstance(value, (int, float)):
        out = float(value)
    elif isinstance(value, str):
        parts = value.split(None, 1)
        try:
            number = float(parts[0])
        except (ValueError, IndexError):
            raise SpecError(f"{where} = {value!r}: expected '<number> <unit>' in {expected}"
                            ) from None
        unit = parts[1].strip() if len(parts) == 2 else ""
        if unit == "":
            out = number
        elif unit not in u.UNIT_FACTORS:
            raise SpecError(f"{where} = {value!r}: unknown unit {unit!r} (expected {expected})")
        elif u.SI_UNIT[unit] != expected:
            raise SpecError(f"{where} = {value!r}: {unit!r} is not a unit of {expected}")
        else:
            out = u.to_si(number, unit)
    else:
        raise SpecError(f"{where} = {value!r}: expected a number in {expected}")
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


def _strut(sec: dict):
    kind = sec.get("type")
    if kind not in REQUIRED_STRUT:
        raise SpecError(f"[strut] type = {kind!r}: expected one of {', '.join(REQUIRED_STRUT)}")
    v = _values(sec, "strut")
    _need(v, "strut", ("stroke_max",) + REQUIRED_STRUT[kind])
    if kind == "linear":
        return LinearStrut(v["stiffness"], v["damping"], v["stroke_max"], v.get("preload", 0.0),
                           seal_friction=v.get("seal_friction", 0.0))
    n = v.get("n", 1.3)
    if kind == "single":
        gas = GasSpring(v["p0"], v["v0"], v["area"], n)
    else:
        gas = TwoStageGasSpring(v["p_low0"], v["v_low0"], v["p_high0"], v["v_high0"],
                                v["area"], n)
    cd = v.get("discharge_coefficient", 0.7)
    main = Orifice(v["orifice_area"], v.get("orifice_area_recoil"), cd)
    recoil = None
    if v.get("recoil_area", 0.0) > 0:
        _need(v, "strut", ("recoil_orifice_compression", "recoil_orifice_recoil"))
        recoil = Orifice(v["recoil_orifice_compression"], v["recoil_orifice_recoil"], cd)
    return OleoStrut(gas=gas, area_inner=gas.area, main_orifice=main,
                     stroke_max=v["stroke_max"], area_recoil=v.get("recoil_area", 0.0),
                     recoil_orifice=recoil, oil_density=v.get("oil_density", 850.0),
                     seal_friction=v.get("seal_friction", 0.0))


def _tyre(sec: dict) -> Tyre:
    v = _values(sec, "tyre")
    count = v.get("count", 1.0)
    if count != int(count):
        raise SpecError(f"[tyre] count = {count!r}: expected a whole number")
    if "stiffness" in v:
        return Tyre.linear(v["stiffness"], int(count), max_deflection=v.get("max_deflection"))
    _need(v, "tyre", ("rated_load", "rated_deflection"))
    return Tyre(v["rated_load"], v["rated_deflection"], v.get("exponent", 1.0), int(count),
                v.get("max_deflection"))


def parse(text: str) -> tuple[str, object]:
    """A spec's TOML text -> ``(name, DropTest)`` or ``(name, ("equivalent", kwargs))``.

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
    try:
        strut = _strut(_section(doc, "strut"))
        tyre = _tyre(_section(doc, "tyre"))
        if ("sink_speed" in d) == ("drop_height" in d):
            raise SpecError("[drop] give exactly one of sink_speed (m/s) or drop_height (m)")
        sink = d["sink_speed"] if "sink_speed" in d else sink_speed_from_height(
            max(d["drop_height"], 0.0), u.g0)
        _need(d, "drop", ("mass_unsprung",))
        kw = {"duration": d.get("duration", 0.8)}
        if "aircraft_mass" in d:
            if "mass_sprung" in d:
                raise SpecError("[drop] give mass_sprung or aircraft_mass (equivalent mass), "
                                "not both")
            return name, ("equivalent", dict(strut=strut, tyre=tyre,
                                             aircraft_mass=d["aircraft_mass"],
                                             mass_unsprung=d["mass_unsprung"], sink_speed=sink,
                                             lift_ratio=d.get("lift_ratio", 1.0), **kw))
        _need(d, "drop", ("mass_sprung",))
        lift = Lift(d.get("lift_ratio", 0.0), d.get("lift_dump_ratio"),
                    d.get("lift_dump_delay", 0.0), d.get("lift_dump_time", 0.5))
        return name, DropTest(strut, tyre, d["mass_sprung"], d["mass_unsprung"], sink,
                              lift=lift, **kw)
    except SpecError:
        raise
    except ValueError as exc:    # a component's own range check
        raise SpecError(str(exc)) from None


def run_spec(path) -> tuple[str, object]:
    """Load ``path`` and run its drop; returns ``(name, DropResult)``."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise SpecError(f"cannot read {path}: {exc.strerror}") from None
    except UnicodeDecodeError:
        raise SpecError(f"{path} is not UTF-8 text") from None
    name, test = parse(text)
    if isinstance(test, tuple):
        return name, DropTest.with_equivalent_mass(**test[1])
    return name, test.run()
