"""Mutation testing of the physics: mutmut, one module at a time, each judged by its own tests.

``make mutate`` (or ``python tools/mutate.py [MODULE ...]``) runs one mutmut
session per entry of :data:`MODULE_TESTS` in a staging copy of the tree under
``.mutmut/<module>/`` (git-ignored by a ``.gitignore`` written there), so a
module's mutants run only the tests listed for it, not the whole suite. Inside
a session mutmut runs, for each mutant, only those listed tests that call the
mutated function. The shared mutmut settings are ``[tool.mutmut]`` in
``pyproject.toml``; this script adds ``only_mutate`` and the test selection.

It prints, per module and in total, the mutants killed (a test failed or the
mutant timed out), survived, and with no covering test, and the diff of every
survivor, marking those argued equivalent in :data:`EQUIVALENT`. The score is
``killed / (total - equivalent)``, shown beside ``killed / total``. The report
goes to ``.mutmut/report.md``; ``--report-only`` rebuilds it from the last run.

Extend it by adding ``"lgmodels/<module>.py": ["tests/<its tests>.py"]`` to
:data:`MODULE_TESTS` (files, folders or pytest node ids ``file::test``; a listed test file
that does not exist stops the run). A
simulation module's session can be limited to its force and energy code by
mutant-name patterns in :data:`SCOPE`; its score then counts those mutants only.

The sessions run with ``NUMBA_DISABLE_JIT=1``: numba would recompile the
compiled drop and landing kernels for every mutant (20-30 s each) and cannot
compile mutmut's trampolines anyway, so the tests run the Python path of the
same source (the laws are ``register_jitable`` functions, the same code in both
paths; the suite passes that way). Run at low priority (``nice``) and one run
at a time: mutmut forks ``--jobs`` workers (default 1 on this shared 2-core
machine).
"""

from __future__ import annotations

import argparse
import fnmatch
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

#: module -> the tests that judge it (files or folders, relative to the repository)
MODULE_TESTS: dict[str, list[str]] = {
    "lgmodels/laws/_xp.py": ["tests/laws"],
    "lgmodels/laws/beam.py": ["tests/laws/test_beam.py", "tests/components/test_tube.py"],
    "lgmodels/laws/energy.py": ["tests/laws/test_energy.py", "tests/laws/test_regulations.py"],
    "lgmodels/laws/gas.py": ["tests/laws/test_gas.py", "tests/components/test_gas_spring.py"],
    "lgmodels/laws/hydraulics.py": ["tests/laws/test_hydraulics.py",
                                    "tests/components/test_orifice.py",
                                    "tests/components/test_strut.py"],
    "lgmodels/laws/regulations.py": ["tests/laws/test_regulations.py"],
    "lgmodels/laws/rotation.py": ["tests/laws/test_rotation.py"],
    "lgmodels/laws/strut.py": ["tests/laws/test_strut.py", "tests/components/test_strut.py"],
    "lgmodels/laws/systems.py": ["tests/laws/test_systems.py"],
    "lgmodels/laws/tyre.py": ["tests/laws/test_tyre.py", "tests/components/test_tyre.py"],
    "lgmodels/components/gas_spring.py": ["tests/components/test_gas_spring.py"],
    "lgmodels/components/orifice.py": ["tests/components/test_orifice.py",
                                       "tests/components/test_strut.py"],
    "lgmodels/components/strut.py": ["tests/components/test_strut.py"],
    "lgmodels/components/tube.py": ["tests/components/test_tube.py"],
    "lgmodels/components/tyre.py": ["tests/components/test_tyre.py"],
    "lgmodels/record.py": ["tests/test_record.py"],
    # the laws and components added for issue 16 (each with the tests that call it)
    "lgmodels/laws/crush.py": ["tests/laws/test_crush.py", "tests/components/test_crash_gear.py"],
    "lgmodels/laws/lift.py": ["tests/components/test_lift.py", "tests/sim/test_landing.py"],
    "lgmodels/laws/soil.py": ["tests/laws/test_soil.py", "tests/components/test_soil.py"],
    "lgmodels/components/crash_gear.py": ["tests/components/test_crash_gear.py",
                                          "tests/sim/test_crash.py"],
    "lgmodels/components/leg.py": ["tests/components/test_leg.py",
                                   "tests/components/test_scalar_laws.py",
                                   "tests/sim/test_landing.py"],
    "lgmodels/components/lift.py": ["tests/components/test_lift.py",
                                    "tests/components/test_scalar_laws.py"],
    "lgmodels/components/soil.py": ["tests/components/test_soil.py"],
    "lgmodels/components/trailing_arm.py": ["tests/components/test_trailing_arm.py",
                                            "tests/sim/test_trailing_arm.py",
                                            "tests/sim/test_trailing_arm_reference.py"],
    "lgmodels/components/tube_chain.py": ["tests/components/test_tube_chain.py",
                                          "tests/sim/test_cantilever.py"],
    "lgmodels/components/wheel.py": ["tests/components/test_wheel.py",
                                     "tests/components/test_scalar_laws.py",
                                     "tests/sim/test_landing.py"],
    # the simulations' force and energy code (run with NUMBA_DISABLE_JIT=1, see mutmut())
    # (not test_drop.py: under NUMBA_DISABLE_JIT its surviving mutants cost minutes each, and
    # test_result.py checks every piece against hand values)
    "lgmodels/sim/result.py": ["tests/sim/test_result.py", "tests/sim/test_crash.py",
                               "tests/sim/test_trailing_arm.py"],
    "lgmodels/sim/cantilever.py": ["tests/sim/test_cantilever.py",
                                   "tests/sim/test_cantilever_closed_form.py"],
    "lgmodels/sim/crash.py": ["tests/sim/test_crash.py", "tests/sim/test_crash_mutants.py"],
    "lgmodels/sim/trailing_arm.py": ["tests/sim/test_trailing_arm.py",
                                     "tests/sim/test_trailing_arm_reference.py",
                                     "tests/sim/test_trailing_arm_mutants.py"],
    # the drop's own checks only: its kernels at a hand-valued state, the sampled efficiency,
    # audit and reaction factor, the free-fall start, the closed form through the rebound
    # (test_drop.py and test_integrate.py under NUMBA_DISABLE_JIT, instrumented, took more than
    # mutmut's whole 1500 s budget before the first mutant: 0 of 537 reached, twice)
    "lgmodels/sim/drop.py": ["tests/sim/test_drop_mutants.py"],
    # test_integrate.py's landing tests only: its drop tests ran the compiled report in pure
    # Python for most of a 600 s budget (261 landing mutants not reached)
    "lgmodels/sim/landing.py": [
        "tests/sim/test_landing.py", "tests/sim/test_landing_mutants.py",
        "tests/sim/test_integrate.py::test_compiled_landing_rhs_equals_the_python_laws",
        "tests/sim/test_integrate.py::"
        "test_landing_without_numba_runs_the_python_rhs_to_the_same_result"],
    "lgmodels/sim/skid.py": ["tests/sim/test_skid.py", "tests/sim/test_skid_mutants.py"],
    "lgmodels/sim/_skid_jit.py": ["tests/sim/test_skid.py", "tests/sim/test_skid_mutants.py"],
}

#: module -> mutmut mutant-name patterns (fnmatch) that limit its session to the force and
#: energy code: the simulations' set-up, plotting and table code is not mutated (a module
#: without an entry is mutated whole)
SCOPE: dict[str, list[str]] = {
    # the pymunk chain's own mutants cost 10-20 s each (the chain is run quasi-statically for
    # 0.8 s per test): its static reference, which the closed form checks, is the session
    "lgmodels/sim/cantilever.py": ["lgmodels.sim.cantilever.x_cantilever_reference*"],
    "lgmodels/sim/crash.py": [
        "lgmodels.sim.crash.x__rhs*", "lgmodels.sim.crash.x__gear_stroke*",
        "lgmodels.sim.crash.x__integrate*", "lgmodels.sim.crash.xǁRigidCrashǁderivatives*",
        "lgmodels.sim.crash.x__rk4_step*", "lgmodels.sim.crash.x__rotation*",
        "lgmodels.sim.crash.x__normalised*", "lgmodels.sim.crash.xǁRigidCrashǁinitial_state*",
        "lgmodels.sim.crash.xǁRigidCrashǁgear_kinematics*",
        "lgmodels.sim.crash.xǁCrashResultǁkinetic_energy*",
        "lgmodels.sim.crash.xǁCrashResultǁaudit*", "lgmodels.sim.crash.xǁCrashResultǁgear_work*"],
    "lgmodels/sim/trailing_arm.py": [
        "lgmodels.sim.trailing_arm.xǁTrailingArmGearǁlever_inertia*",
        "lgmodels.sim.trailing_arm.xǁTrailingArmGearǁ_reference_rhs*",
        "lgmodels.sim.trailing_arm.x__scene_loop*",
        "lgmodels.sim.trailing_arm.xǁTrailingArmGearǁ_ground*",
        "lgmodels.sim.trailing_arm.xǁTrailingArmGearǁ_split_strut*",
        "lgmodels.sim.trailing_arm.x__build_scene*", "lgmodels.sim.trailing_arm.x__run_scene*",
        "lgmodels.sim.trailing_arm.xǁLinkageResultǁ_build*"],
    "lgmodels/sim/drop.py": [
        "lgmodels.sim.drop.x__*", "lgmodels.sim.drop.x_drop_*",
        "lgmodels.sim.drop.xǁDropTestǁinitial_stroke*",
        "lgmodels.sim.drop.xǁDropTestǁkernel_params*",
        "lgmodels.sim.drop.xǁDropTestǁrhs_function*",
        "lgmodels.sim.drop.xǁDropResultǁfrom_states*",
        "lgmodels.sim.drop.xǁDropResultǁreaction_factor*",
        "lgmodels.sim.drop.xǁDropResultǁefficiency*"],
    "lgmodels/sim/landing.py": [
        "lgmodels.sim.landing.x_landing_rhs*",
        "lgmodels.sim.landing.xǁPlanarLandingǁ_initial_state*",
        "lgmodels.sim.landing.xǁPlanarLandingǁrhs_function*",
        "lgmodels.sim.landing.xǁPlanarLandingǁ_kernel_params*",
        "lgmodels.sim.landing.xǁLandingResultǁfrom_states*",
        "lgmodels.sim.landing.xǁLegSeriesǁpeak_stress*",
        "lgmodels.sim.landing.x_landing_series*", "lgmodels.sim.landing.x_landing_stops*",
        "lgmodels.sim.landing.xǁLandingResultǁ_build*"],
    # the skid's soil, damper and hinge forces and its energy sums are in _skid_jit.py now:
    # skid.py keeps the loop, the kernel's packing and the result's audit
    "lgmodels/sim/skid.py": [
        "lgmodels.sim.skid.x__simulate*", "lgmodels.sim.skid.xǁ_Sceneǁkernel_arrays*",
        "lgmodels.sim.skid.xǁ_Recordǁtrimmed*", "lgmodels.sim.skid.xǁ_Recordǁresult*",
        "lgmodels.sim.skid.xǁSkidResultǁaudit*", "lgmodels.sim.skid.xǁSkidResultǁload_factor*"],
    "lgmodels/sim/_skid_jit.py": [
        "lgmodels.sim._skid_jit.x__hinges*", "lgmodels.sim._skid_jit.x__soil*",
        "lgmodels.sim._skid_jit.x__dampers*", "lgmodels.sim._skid_jit.x_step_forces*",
        "lgmodels.sim._skid_jit.x_store_sample*", "lgmodels.sim._skid_jit.x_pack*"],
}

_NO_DTYPE = ("no float dtype: integer or list input gives the same values (every result "
             "passes through float() or a true division)")

_SAME_LAW = ("the strut's has_kernel test mutated (or its unused default): a strut with kernel "
             "parameters then takes the other branch, its scalar_force_and_dissipation (that "
             "same strut_forces_scalar) or its array force law (tested equal to it; the same "
             "touchdown stroke to the last bit for the three test struts): one law, another "
             "speed")
_F0_NONNEG = ("the first branch (and its xtol) only at f(0) = 0: f(0) = F(0) + L m2/(m1 + m2) "
              ">= 0 (no strut pulls at zero stroke and rest), and at f(0) = 0 brentq returns "
              "the bracket end 0.0 in either branch; F(1 m) >= F(0), so f(1) <= 0 only where "
              "f(0) = 0 too")
_MONOTONE = ("a wider bracket for the touchdown stroke: the force rises with the stroke, so it "
             "holds the same single root (found within 4e-15 m of the nominal bracket's)")

#: surviving mutant -> why it cannot change any result (reviewed by hand; a name no longer
#: produced, after a source change, simply drops out, and a new survivor shows unexplained)
EQUIVALENT: dict[str, str] = {
    "lgmodels.sim._skid_jit.x_pack__mutmut_6":
        "astype(None) is astype(float64) (numpy's default dtype): the concatenated floats are "
        "float64 either way (checked: identical array and dtype)",
    "lgmodels.laws._xp.x_maximum__mutmut_4":
        "`>=` for `>`: at a == b either operand is the same value",
    "lgmodels.laws._xp.x_minimum__mutmut_4":
        "`<=` for `<`: at a == b either operand is the same value",
    "lgmodels.laws.beam.x_ramberg_osgood_stress__mutmut_22":
        "`<` for `<=` at exactly the ultimate strain: brentq then returns the ultimate "
        "stress to its xtol (1e-3 Pa)",
    "lgmodels.laws.beam.x_ramberg_osgood_stress__mutmut_32":
        "xtol dropped: brentq's default 2e-12 Pa is only more exact than 1e-3 Pa",
    "lgmodels.laws.beam.x_ramberg_osgood_stress__mutmut_44":
        "xtol 1 Pa for 1e-3 Pa: 2e-9 of a 500 MPa stress, below every tolerance of the study",
    "lgmodels.laws.beam.x_moment_curvature__mutmut_1":
        "25 Gauss rings for 24: another quadrature of the same integral (changes M by 1e-14)",
    "lgmodels.laws.beam.x_moment_curvature__mutmut_2":
        "49 angular cells for 48: another quadrature of the same integral (changes M by "
        "at most 4e-4, at 2 1/m)",
    "lgmodels.laws.beam.x_moment_curvature__mutmut_27":
        "cells over a quarter turn: sigma(y) y has |sin| symmetry, a quarter turn "
        "integrates the same moment",
    "lgmodels.laws.beam.x_moment_curvature__mutmut_28":
        "midpoints shifted one cell back: the same 48 angles modulo 2 pi",
    "lgmodels.laws.beam.x_moment_curvature__mutmut_30":
        "midpoints shifted one cell on: the same 48 angles modulo 2 pi",
    "lgmodels.laws.beam.x_moment_curvature__mutmut_31":
        "cells over 3 pi for 2 pi: the integrand has period pi, three periods at the same "
        "weight give the same mean",
    "lgmodels.laws.beam.x_bilinear_fit__mutmut_48":
        "13 sample curvatures for 12: a sampling choice the docstring leaves open; the slope "
        "moves 0.14 %, within the line's own 2 % misfit",
    "lgmodels.laws.beam.x_bilinear_fit__mutmut_49":
        "the first fitted sample dropped: a sampling choice; the slope moves 0.12 %, within "
        "the line's own 2 % misfit",
    "lgmodels.laws.beam.x_bilinear_fit__mutmut_46":
        "50 sample curvatures (numpy's default) for 12: a sampling choice; the slope moves "
        "1.3 %, within the line's own 2 % misfit",
    "lgmodels.laws.beam.x_hinge_return_map__mutmut_10":
        "`<` for `<=` at zero excess: the plastic step is then 0 either way",
    "lgmodels.laws.beam.x_hinge_return_map__mutmut_20":
        "`>=` for `>`: a zero trial moment has a negative excess (My > 0), never reaching "
        "this line",
    "lgmodels.laws.gas.x_two_stage_pressures__mutmut_13":
        "`<=` for `<` at the engagement volume: both stages give P_H0 there",
    "lgmodels.laws.gas.x_two_stage_energy__mutmut_13":
        "`<=` for `<` at the engagement volume: both stages store the same energy there",
    "lgmodels.laws.rotation.x_quat_from_axis_angle__mutmut_3":
        "no float dtype: dividing by the norm makes an integer axis float anyway",
    "lgmodels.laws.rotation.x_quat_from_axis_angle__mutmut_5":
        "no float dtype: dividing by the norm makes an integer axis float anyway",
    "lgmodels.laws.strut.x_end_stop_energy__mutmut_2":
        "`-` for `+`: at most one of the two penetrations is non-zero, and it is squared",
    "lgmodels.components.gas_spring.x__solve_stroke__mutmut_15":
        "`<` for `<=` at load == preload: brentq finds the root at 0, the value returned",
    "lgmodels.components.gas_spring.x__solve_stroke__mutmut_20":
        "`>` for `>=` at load == the force at the bracket end: brentq finds that end",
    "lgmodels.components.gas_spring.x__solve_stroke__mutmut_32":
        "xtol dropped: brentq's default 2e-12 m for 1e-12 m on the stroke",
    "lgmodels.components.gas_spring.xǁGasSpringǁpressure__mutmut_2":
        "index 1 for 0: a single chamber returns its one pressure twice",
    "lgmodels.components.gas_spring.xǁTwoStageGasSpringǁfrom_sizing__mutmut_101":
        "the engagement check at n = 1.3 for n_static: the check fired for none of 165 "
        "sampled tables (the volumes check fails first)",
    "lgmodels.components.gas_spring.xǁTwoStageGasSpringǁfrom_sizing__mutmut_103":
        "the engagement check's message: that check fired for none of 165 sampled tables",
    "lgmodels.components.gas_spring.xǁTwoStageGasSpringǁfrom_sizing__mutmut_84":
        "`<` for `<=` on v_low0: a volume of exactly 0 is rejected by the constructor "
        "(v_low0 must be > 0) one line later",
    "lgmodels.components.gas_spring.xǁTwoStageGasSpringǁfrom_sizing__mutmut_86":
        "`<` for `<=` on v_high0: a volume of exactly 0 is rejected by the constructor "
        "(v_high0 must be > 0) one line later",
    "lgmodels.components.gas_spring.xǁTwoStageGasSpringǁfrom_sizing__mutmut_102":
        "`>` for `>=` in the engagement check: an exact tie of two computed floats",
    "lgmodels.components.strut.xǁOleoStrutǁforces__mutmut_17":
        "ΔP_E = 1 Pa without a recoil orifice: it multiplies A_E, which is then 0",
    "lgmodels.components.tyre.xǁTyreǁlinear__mutmut_19":
        "exponent=1.0 dropped: the field's default is 1.0",
    "lgmodels.record.xǁReproductionRecordǁwrite_csv__mutmut_2":
        "index=None for False: pandas reads it as false, no index column either way",
    "lgmodels.laws.crush.x_linear_oleo_force__mutmut_3":
        "`>=` for `>` at damping force == relief force: capping it to itself changes nothing",
    "lgmodels.laws.crush.x_solid_stop_force__mutmut_5":
        "`>=` for `>` at stroke == limit: k (s - s_max) is 0 there",
    "lgmodels.laws.soil.x_skid_friction_force__mutmut_25":
        "`<=` for `<` at zero speed: the level m |v| / dt is 0, +0 and -0 are equal",
    "lgmodels.components.soil.xǁSoilContactǁstored_energy__mutmut_3":
        "`>=` for `>` at zero penetration: p = 0 stores 0 either way",
    "lgmodels.components.lift.xǁLiftǁfraction__mutmut_3":
        "ratio - 0.0 t for ratio + 0.0 t: adding or subtracting zero (t finite)",
    "lgmodels.components.lift.xǁLiftǁkernel_params__mutmut_12":
        "flag 2.0 for 1.0: lift_fraction_scalar reads `dumped` as a truth value only",
    "lgmodels.components.lift.xǁLiftǁkernel_params__mutmut_7":
        "dump_ratio 1.0 for 0.0 when not dumped: lift_fraction_scalar does not read it then",
    "lgmodels.components.tube_chain.xǁHingeSetǁ__post_init____mutmut_1":
        "'' for None before bind(): torques() cannot run unbound either way (TypeError)",
    "lgmodels.components.tube_chain.xǁHingeSetǁ__post_init____mutmut_2":
        "_offset None before bind(): bind() sets it, and torques() needs bind()",
    "lgmodels.components.tube_chain.xǁHingeSetǁ__post_init____mutmut_3":
        "_offset False before bind(): bind() sets it, and torques() needs bind()",
    "lgmodels.components.tube_chain.xǁHingeSetǁbind__mutmut_5":
        "`=` for `+=` on the incidence: each hinge has its own column, no cell is hit twice",
    "lgmodels.components.tube_chain.xǁHingeSetǁfrom_rows__mutmut_19":
        "no float dtype on theta0: it only enters float arithmetic with the float state",
    "lgmodels.components.tube_chain.xǁHingeSetǁfrom_rows__mutmut_21":
        "no float dtype on theta0: it only enters float arithmetic with the float state",
    "lgmodels.components.tube_chain.xǁHingeSetǁfrom_rows__mutmut_26":
        "no float dtype on the damping: it only multiplies the float rates",
    "lgmodels.components.tube_chain.xǁHingeSetǁfrom_rows__mutmut_28":
        "no float dtype on the damping: it only multiplies the float rates",
    "lgmodels.components.crash_gear.xǁGearSpringǁ__post_init____mutmut_22":
        "no float dtype on the axis: dividing by the norm makes it float anyway",
    "lgmodels.components.crash_gear.xǁGearSpringǁ__post_init____mutmut_24":
        "no float dtype on the axis: dividing by the norm makes it float anyway",
    "lgmodels.components.crash_gear.xǁGearSpringǁ__post_init____mutmut_7":
        "`<=` for `<` at an axis norm of exactly 1e-9: degenerate either way",
    "lgmodels.components.crash_gear.xǁTwoStageCrashGearǁforce_rate__mutmut_21":
        "`>=` for `>` at f_all == F_c: both branches give F_c, and the series rate "
        "(F_c - k s_o)/c is then the rate itself",
    "lgmodels.sim.result.x_first_crossing__mutmut_4":
        _NO_DTYPE,
    "lgmodels.sim.result.x_first_crossing__mutmut_6":
        _NO_DTYPE,
    "lgmodels.sim.result.x_first_crossing__mutmut_9":
        _NO_DTYPE,
    "lgmodels.sim.result.x_first_crossing__mutmut_11":
        _NO_DTYPE,
    "lgmodels.sim.result.x_peak_of__mutmut_5":
        _NO_DTYPE,
    "lgmodels.sim.result.x_peak_of__mutmut_7":
        _NO_DTYPE,
    "lgmodels.sim.result.x_peak_of__mutmut_13":
        _NO_DTYPE,
    "lgmodels.sim.result.x_peak_of__mutmut_15":
        _NO_DTYPE,
    "lgmodels.sim.result.x_peak_of__mutmut_17":
        _NO_DTYPE,
    "lgmodels.sim.result.x_peak_of__mutmut_19":
        _NO_DTYPE,
    "lgmodels.sim.result.x_refined_peak__mutmut_7":
        _NO_DTYPE,
    "lgmodels.sim.result.x_refined_peak__mutmut_9":
        _NO_DTYPE,
    "lgmodels.sim.result.x_refined_peak__mutmut_11":
        _NO_DTYPE,
    "lgmodels.sim.result.x_refined_peak__mutmut_13":
        _NO_DTYPE,
    "lgmodels.sim.result.x_peak_of__mutmut_78":
        "`a <= 0` for `a < 0`: at an interior first argmax y0 < y1 >= y2, so a < 0 always",
    "lgmodels.sim.result.x_peak_of__mutmut_79":
        "`a < 1` for `a < 0`: at an interior first argmax y0 < y1 >= y2, so a < 0 always",
    "lgmodels.sim.result.x_peak_of__mutmut_85":
        "`t0 < tv` for `t0 <= tv`: the vertex of a parabola with y0 < y1 >= y2 lies past "
        "(t0 + t1)/2, never at t0",
    "lgmodels.sim.result.x_peak_of__mutmut_86":
        "`tv < t2` for `tv <= t2`: the vertex lies before (t1 + t2)/2 when y1 >= y2, never at t2",
    "lgmodels.sim.crash.xǁRigidCrashǁinitial_state__mutmut_6":
        "no float dtype: concatenated with float arrays, the state vector is float anyway",
    "lgmodels.sim.crash.xǁRigidCrashǁinitial_state__mutmut_8":
        "no float dtype: concatenated with float arrays, the state vector is float anyway",
    "lgmodels.sim.crash.xǁRigidCrashǁinitial_state__mutmut_10":
        "no float dtype: concatenated with float arrays, the state vector is float anyway",
    "lgmodels.sim.crash.xǁRigidCrashǁinitial_state__mutmut_12":
        "no float dtype: concatenated with float arrays, the state vector is float anyway",
    "lgmodels.sim.crash.xǁRigidCrashǁinitial_state__mutmut_14":
        "no float dtype: concatenated with float arrays, the state vector is float anyway",
    "lgmodels.sim.crash.xǁRigidCrashǁinitial_state__mutmut_16":
        "no float dtype: concatenated with float arrays, the state vector is float anyway",
    "lgmodels.sim.trailing_arm.x__build_scene__mutmut_9":
        "damping=1.0 dropped: new_space's default is 1.0",
    "lgmodels.sim.trailing_arm.x__build_scene__mutmut_10":
        "21 solver iterations for 20: a solver setting for the two joints (DESIGN: >= 10), not a law",
    "lgmodels.sim.trailing_arm.x__build_scene__mutmut_28":
        "float('INF') is float('inf')",
    "lgmodels.sim.trailing_arm.x__build_scene__mutmut_63":
        "a groove 11 m down for 10: the runner moves centimetres",
    "lgmodels.sim.trailing_arm.x__build_scene__mutmut_65":
        "a groove 11 m up for 10: the runner moves centimetres",
    "lgmodels.sim.trailing_arm.x__build_scene__mutmut_67":
        "the runner held on the groove at (0, 1) for its origin: it never turns (infinite moment), so every point of it keeps x = 0 alike",
    "lgmodels.sim.trailing_arm.x__run_scene__mutmut_11":
        "dtype None (or none) on p's list of Python floats and ints gives float64: the same array (measured: linear, oleo and 40-element gears)",
    "lgmodels.sim.trailing_arm.x__run_scene__mutmut_13":
        "dtype None (or none) on p's list of Python floats and ints gives float64: the same array (measured: linear, oleo and 40-element gears)",
    "lgmodels.sim.trailing_arm.x__run_scene__mutmut_21":
        "dtype None (or none) on the strut's kernel_params, float() each, gives float64: the same array (measured: linear, oleo, split)",
    "lgmodels.sim.trailing_arm.x__run_scene__mutmut_23":
        "dtype None (or none) on the strut's kernel_params, float() each, gives float64: the same array (measured: linear, oleo, split)",
    "lgmodels.sim.trailing_arm.x__run_scene__mutmut_26":
        "dtype None (or none) on the tyre's kernel_params, float() each, gives float64: the same array (measured)",
    "lgmodels.sim.trailing_arm.x__run_scene__mutmut_28":
        "dtype None (or none) on the tyre's kernel_params, float() each, gives float64: the same array (measured)",
    "lgmodels.sim.trailing_arm.x__run_scene__mutmut_62":
        "the Python path's step lambda ignores its space argument: 0, None and 1 alike",
    "lgmodels.sim.trailing_arm.x__run_scene__mutmut_75":
        "the Python path's step lambda ignores its space argument: 0, None and 1 alike",
    "lgmodels.sim.trailing_arm.xǁLinkageResultǁ_build__mutmut_15":
        "+lc sin(phi) w for -: vcx enters only as vcx**2 in kin, and (-a)**2 is a**2 bit for bit",
    "lgmodels.sim.trailing_arm.xǁLinkageResultǁ_build__mutmut_64":
        "+ stored_energy(0.0) for -: it is exactly 0.0 for both struts (energy from zero stroke; measured linear and oleo), and x + 0.0 is x - 0.0",
    "lgmodels.sim.trailing_arm.xǁLinkageResultǁ_build__mutmut_136":
        "f_t and f_s reach _build as float64 arrays from both engines (measured): np.asarray with dtype None or none returns them unchanged",
    "lgmodels.sim.trailing_arm.xǁLinkageResultǁ_build__mutmut_138":
        "f_t and f_s reach _build as float64 arrays from both engines (measured): np.asarray with dtype None or none returns them unchanged",
    "lgmodels.sim.trailing_arm.xǁLinkageResultǁ_build__mutmut_140":
        "f_t and f_s reach _build as float64 arrays from both engines (measured): np.asarray with dtype None or none returns them unchanged",
    "lgmodels.sim.trailing_arm.xǁLinkageResultǁ_build__mutmut_142":
        "f_t and f_s reach _build as float64 arrays from both engines (measured): np.asarray with dtype None or none returns them unchanged",
    "lgmodels.sim.crash.x__normalised__mutmut_20":
        "q1 n for q1 / n: after an RK4 step of a unit quaternion n = 1 to about 1e-13, "
        "and the next step normalises again",
    "lgmodels.sim.crash.x__normalised__mutmut_24":
        "q3 n for q3 / n: after an RK4 step of a unit quaternion n = 1 to about 1e-13, "
        "and the next step normalises again",
    "lgmodels.sim.landing.xǁPlanarLandingǁrhs_function__mutmut_14":
        "no float dtype: the integrator hands the right-hand side a float state",
    "lgmodels.sim.landing.xǁPlanarLandingǁrhs_function__mutmut_16":
        "no float dtype: the integrator hands the right-hand side a float state",
    "lgmodels.sim.landing.xǁPlanarLandingǁrhs_function__mutmut_5":
        "t = None for t: the landing is autonomous, landing_rhs never reads t",
    "lgmodels.sim.landing.xǁPlanarLandingǁrhs_function__mutmut_17":
        "takes_array None for True: integrate then hands compiled() y.tolist(), which it turns "
        "back into the same float array",
    "lgmodels.sim.landing.xǁPlanarLandingǁrhs_function__mutmut_18":
        "takes_array False for True: integrate then hands compiled() y.tolist(), which it turns "
        "back into the same float array",
    "lgmodels.sim.landing.xǁPlanarLandingǁrhs_function__mutmut_27":
        "dy starting at 1.0 for 0.0: landing_rhs writes every row of dy (body, strokes, wheels, "
        "the three energies)",
    "lgmodels.sim.landing.xǁPlanarLandingǁrhs_function__mutmut_28":
        "t = None for t (Python path): the landing is autonomous, landing_rhs never reads t",
    "lgmodels.sim.landing.xǁLandingResultǁfrom_states__mutmut_7":
        "one column more than 9 n + 1: the extra trailing None column is never read (_build reads"
        " columns 0 .. 9 n)",
    "lgmodels.sim.landing.xǁLegSeriesǁpeak_stress__mutmut_6":
        "the root-stress peak's name: peak_stress returns only its .value [Pa]",
    "lgmodels.sim.landing.xǁLegSeriesǁpeak_stress__mutmut_8":
        "the root-stress peak's unit: peak_stress returns only its .value [Pa]",
    "lgmodels.sim.landing.xǁLegSeriesǁpeak_stress__mutmut_12":
        "the root-stress peak's name: peak_stress returns only its .value [Pa]",
    "lgmodels.sim.landing.xǁLegSeriesǁpeak_stress__mutmut_13":
        "the root-stress peak's name: peak_stress returns only its .value [Pa]",
    "lgmodels.sim.landing.xǁLegSeriesǁpeak_stress__mutmut_14":
        "the root-stress peak's unit: peak_stress returns only its .value [Pa]",
    "lgmodels.sim.landing.xǁLegSeriesǁpeak_stress__mutmut_15":
        "the root-stress peak's unit: peak_stress returns only its .value [Pa]",
    "lgmodels.sim.landing.xǁLegSeriesǁpeak_stress__mutmut_16":
        "the root-stress peak's unit: peak_stress returns only its .value [Pa]",
    "lgmodels.sim.skid.xǁ_Sceneǁkernel_arrays__mutmut_12":
        "the dampers' array flat instead of (d, 5): pack ravels it anyway",
    "lgmodels.sim.skid.xǁ_Sceneǁkernel_arrays__mutmut_14":
        "no float dtype for the dampers' array: pack casts it to float64,"
        " the same values",
    "lgmodels.sim.skid.xǁ_Sceneǁkernel_arrays__mutmut_16":
        "no float dtype for the dampers' array: pack casts it to float64,"
        " the same values",
    "lgmodels.sim.skid.xǁ_Sceneǁkernel_arrays__mutmut_21":
        "reshape(-2, 5) for (-1, 5): numpy takes any negative size as the"
        " unknown one, and pack ravels it anyway",
    "lgmodels.sim.skid.x__simulate__mutmut_18":
        "one record row more: trimmed() keeps the stop_at // every + 1 rows used",
    "lgmodels.sim.skid.x__simulate__mutmut_42":
        "a sixth work entry: the kernels write and read entries 0-4 only",
    "lgmodels.sim.skid.x__simulate__mutmut_47":
        "no int64 dtype for the skid rows: an array of Python ints is int64"
        " already (and the same row numbers in any int type)",
    "lgmodels.sim.skid.x__simulate__mutmut_49":
        "no int64 dtype for the skid rows: an array of Python ints is int64"
        " already (and the same row numbers in any int type)",
    "lgmodels.sim.skid.x__simulate__mutmut_61":
        "no compiled advance between samples: the Python loop takes the same steps with the"
        " same kernels (test_the_compiled_steps_between_samples_are_the_python_loops_steps:"
        " identical samples)",
    "lgmodels.sim.skid.x__simulate__mutmut_62":
        "no compiled advance between samples: the Python loop takes the same steps with the"
        " same kernels (test_the_compiled_steps_between_samples_are_the_python_loops_steps:"
        " identical samples)",
    "lgmodels.sim.skid.x__simulate__mutmut_98":
        "k >= 0 for k > 0: at k = 0 the fuselage moves at -sink_speed <= 0,"
        " so the rebound test is false either way",
    "lgmodels.sim.skid.x__simulate__mutmut_99":
        "k > 1 for k > 0: one step after touchdown the fuselage still sinks"
        " at about -sink_speed, so the rebound test is false at k = 1 either way",
    "lgmodels.sim.skid.x__simulate__mutmut_100":
        "`>=` for `>` at a fuselage speed of exactly 0.0 m/s on a sample: a"
        " tie of a computed float",
    "lgmodels.sim._skid_jit.x__soil__mutmut_16":
        "`>=` for `>` at exactly zero penetration: soil_normal_force gives N = 0 there (it"
        " needs p > 0), so F = 0, and the work and energy terms add 0",
    "lgmodels.components.trailing_arm.xǁTrailingArmGeometryǁ__post_init____mutmut_65":
        "`<=` for `<` at a strut exactly 1 mm long: a tie of a computed length, degenerate "
        "either way",
    "lgmodels.components.trailing_arm.xǁTrailingArmGeometryǁ__post_init____mutmut_72":
        "`<=` for `<` at a motion ratio of exactly 1e-4 m/rad: a tie of a computed "
        "derivative, degenerate either way",
    "lgmodels.sim.crash.x__derivatives__mutmut_8":
        "y[3:8] for y[3:7]: _normalised reads q[0..3] only, the fifth entry is never read",
    "lgmodels.components.tube_chain.xǁHingeSetǁtorques__mutmut_4":
        "always subtracting theta0: _offset is False only when every theta0 is 0",
    "lgmodels.components.crash_gear.xǁTwoStageCrashGearǁforce_rate__mutmut_5":
        "`oleo <= 1.0` for `<= 0.0` when stroke <= 0: stroke = oleo + crushed with crushed "
        ">= 0, so stroke <= 0 already means oleo <= 0",
    # drop.py (measured 14 Dec 2026: the roots below by both branches and brackets, for the
    # three test struts of tests/sim/test_drop_mutants.py)
    "lgmodels.sim.drop.x__drag__mutmut_1":
        "the spin-up's law without a spin-up: its parameters are then all 0, mu_peak = 0 gives "
        "mu = 0 and a drag of exactly 0.0 N",
    "lgmodels.sim.drop.xǁDropTestǁkernel_params__mutmut_9":
        "spin-up flag 2.0 for 1.0: the kernels read it only as `== 0.0`",
    **{f"lgmodels.sim.drop.xǁDropTestǁinitial_stroke__mutmut_{i}": _SAME_LAW for i in
       (10, 12, 15, 16, 17, 18, 19)},
    **{f"lgmodels.sim.drop.xǁDropTestǁrhs_function__mutmut_{i}": _SAME_LAW for i in
       (3, 5, 8, 9, 10, 11, 12)},
    "lgmodels.sim.drop.xǁDropTestǁinitial_stroke__mutmut_42": _F0_NONNEG,
    "lgmodels.sim.drop.xǁDropTestǁinitial_stroke__mutmut_43": _F0_NONNEG,
    "lgmodels.sim.drop.xǁDropTestǁinitial_stroke__mutmut_52": _F0_NONNEG,
    "lgmodels.sim.drop.xǁDropTestǁinitial_stroke__mutmut_54": _F0_NONNEG,
    "lgmodels.sim.drop.xǁDropTestǁinitial_stroke__mutmut_62":
        "xtol dropped: brentq's default 2e-12 m for 1e-12 m (the same root to the last bit for "
        "the three test struts)",
    "lgmodels.sim.drop.xǁDropTestǁinitial_stroke__mutmut_64": _MONOTONE,
    "lgmodels.sim.drop.xǁDropTestǁinitial_stroke__mutmut_65": _MONOTONE,
    "lgmodels.sim.drop.xǁDropTestǁrhs_function__mutmut_16":
        "dy starting at 1.0 for 0.0: drop_rhs writes all eight rows",
    "lgmodels.sim.drop.xǁDropTestǁrhs_function__mutmut_31":
        "dy starting at 1.0 for 0.0: drop_motion writes all eight rows",
    # crash.py's compiled loop (measured 15 Dec 2026, 00:17-00:30)
    **{f"lgmodels.sim.crash.x__integrate__mutmut_{i}":
       "one row more in an output array: _integrate returns the first n <= steps + 1 rows"
       for i in (7, 11, 15, 19)},
    **{f"lgmodels.sim.crash.x__integrate__mutmut_{i}":
       "pins as 0.0/1.0 for False/True: read only as truth values and compared with the "
       "bool of packed_after_step (True == 1.0)" for i in (22, 24)},
    **{f"lgmodels.sim.crash.x__integrate__mutmut_{i}":
       "pin steps as floats: _run turns each into int(k) (or None for k < 0), the same step"
       for i in (28, 31)},
    "lgmodels.sim.crash.x__gear_stroke__mutmut_54":
        "`>` for `>=` at an axis component of exactly -1e-9 toward the ground: a tie of a "
        "computed float, degenerate either way",
    "lgmodels.sim.crash.x__integrate__mutmut_33":
        "a never-sheared mark of -2 for -1: read only as `< 0`",
    **{f"lgmodels.sim.crash.x__integrate__mutmut_{i}":
       "the pin-step guard `<= 0` / `< 1` for `< 0`: the pins change once (False to True, "
       "never back), so the step is written once either way" for i in (118, 119)},
    # (15 Dec 2026, 00:41-00:43: the last four of its loop; the other 11 are killed by
    # tests/sim/test_crash_mutants.py's loop tests)
    "lgmodels.sim.crash.x__integrate__mutmut_42":
        "n = 1 for 0 before the loop: the loop runs at least once (range(steps + 1), steps >= 0)"
        " and sets n = k + 1 before either break, so the initial n is never read",
    "lgmodels.sim.crash.x__integrate__mutmut_44":
        "a no-mismatch mark of -2 for -1: read only as `>= 0`, here and in run() (its only "
        "caller besides the compiled-equals-Python test, which compares both paths alike)",
    "lgmodels.sim.crash.x__integrate__mutmut_47":
        "range(steps + 2) for steps + 1: every pass that does not break earlier reaches "
        "`k == steps` and breaks, so k = steps + 1 never runs",
    "lgmodels.sim.crash.x__integrate__mutmut_147":
        "an RK4 step also at k = taken - 2: at k = taken - 1 y[:] = start_states[k] overwrites "
        "the whole state, and _rk4_step writes only y and its scratch rows (each written "
        "before it is read), never the pins (the restart test's states stay bit-equal)",
    **{f"lgmodels.sim.crash.xǁRigidCrashǁderivatives__mutmut_{i}":
       "no float dtype on the state: every caller hands a float state (initial_state, the "
       "integrator's stages)" for i in (4, 6)},
    **{f"lgmodels.sim.crash.xǁRigidCrashǁgear_kinematics__mutmut_{i}":
       "no float dtype on the state: every caller hands a float state (initial_state, the "
       "integrator's stages)" for i in (3, 5)},
    **{f"lgmodels.sim.crash.xǁRigidCrashǁderivatives__mutmut_{i}":
       "no bool dtype on the pins: a list of Python bools is a bool array already (and a "
       "crash without gears never reads the empty one)" for i in (11, 13)},
    **{f"lgmodels.sim.crash.x__normalised__mutmut_{i}":
       "a quaternion component times n for over n: after an RK4 step of a unit quaternion "
       "n = 1 to about 1e-13, and the next step normalises again" for i in (11, 13)},
    "lgmodels.sim.landing.xǁPlanarLandingǁ_kernel_params__mutmut_10":
        "lift-law flag 2.0 for 1.0: landing_rhs reads it only as `> 0.0`",
    **{f"lgmodels.sim.landing.xǁPlanarLandingǁ_kernel_params__mutmut_{i}":
       "an angle handed with the lift law off: landing_rhs reads the two angles only when "
       "the flag p[4] is on" for i in (13, 14, 18)},
    "lgmodels.sim.landing.x_landing_stops__mutmut_9":
        "stop stiffness 1 N/m for 0 outside the stops: a leg there has no bump or top-out "
        "penetration, and end_stop_force multiplies by (p > 0): 0 N either way, 0 J stored",
    "lgmodels.sim.landing.xǁLandingResultǁ_build__mutmut_12":
        "a window also on a fine window's legs: LegSeries.peak reads a window's LegSeries "
        "only for its time and series arrays, never its own window",
}

#: mutmut's exit-code statuses counted as killed
KILLED = {"killed", "timeout", "caught by type check"}
#: mutmut's status of a mutant a stopped (``--budget``) session did not reach
NOT_RUN = "not checked"
WORK = ROOT / ".mutmut"


def toml_value(v) -> str:
    """A TOML literal for the simple values mutmut's settings use."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v)
    return "[" + ", ".join(toml_value(x) for x in v) + "]"


def staged_pyproject(module: str, tests: list[str]) -> str:
    """The repository's pyproject.toml with its ``[tool.mutmut]`` narrowed to one module."""
    text = (ROOT / "pyproject.toml").read_text()
    base = tomllib.loads(text).get("tool", {}).get("mutmut", {})
    cfg = {**base, "only_mutate": [module], "pytest_add_cli_args_test_selection": tests}
    # drop the original table (up to the next table header), append the narrowed one
    text = re.sub(r"(?ms)^\[tool\.mutmut\]\n.*?(?=^\[|\Z)", "", text)
    body = "\n".join(f"{k} = {toml_value(v)}" for k, v in cfg.items())
    return text.rstrip() + "\n\n[tool.mutmut]\n" + body + "\n"


def stage(module: str, tests: list[str], keep: bool) -> Path:
    """A fresh copy of the package, the tests and the narrowed pyproject for one module."""
    # a test may be named by its pytest node id (file::test): the file must exist
    missing = [t for t in tests if not (ROOT / t.split("::")[0]).exists()]
    if missing:
        raise SystemExit(f"{module}: MODULE_TESTS lists missing tests {missing}")
    work = staged(module)
    if work.exists() and not keep:
        shutil.rmtree(work)
    work.mkdir(parents=True, exist_ok=True)
    (WORK / ".gitignore").write_text("*\n")
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc")
    for name in ("lgmodels", "tests"):
        shutil.copytree(ROOT / name, work / name, ignore=ignore, dirs_exist_ok=True)
    (work / "pyproject.toml").write_text(staged_pyproject(module, tests))
    return work


def mutmut(work: Path, *args: str, check: bool = True, budget: float | None = None) -> str:
    """Run ``mutmut ARGS`` in ``work`` (without PYTHONPATH: the mutants must be imported).

    ``budget`` [s]: stop the session (and its workers) after that long; the mutants not
    reached stay "not checked" and are reported as not run, outside the score.
    """
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["HYPOTHESIS_PROFILE"] = "ci"
    # numba would recompile the kernels for every mutant (20-30 s each) and cannot compile
    # mutmut's trampolines anyway: the tests run the Python path of the same source (the
    # suite passes that way: `NUMBA_DISABLE_JIT=1 pytest tests/sim`)
    env["NUMBA_DISABLE_JIT"] = "1"
    # the staged copy has no data/: the studies' loaders read the repository's
    env["LGMODELS_DATA"] = str(ROOT / "data")
    if budget is not None:
        child = subprocess.Popen([sys.executable, "-m", "mutmut", *args], cwd=work, env=env,
                                 stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                 start_new_session=True)
        try:
            child.wait(timeout=budget)
        except subprocess.TimeoutExpired:
            os.killpg(child.pid, signal.SIGTERM)
            child.wait()
        return ""
    proc = subprocess.run([sys.executable, "-m", "mutmut", *args], cwd=work, env=env,
                          capture_output=True, text=True)
    if check and proc.returncode != 0:
        sys.stdout.write(proc.stdout[-4000:] + proc.stderr[-4000:])
        raise SystemExit(f"mutmut {' '.join(args)} failed in {work} (exit {proc.returncode})")
    return proc.stdout


def statuses(work: Path) -> dict[str, str]:
    """Mutant name -> mutmut status, from ``mutmut results --all true``."""
    out = {}
    for line in mutmut(work, "results", "--all", "true").splitlines():
        name, sep, status = line.strip().rpartition(": ")
        if sep and name:
            out[name] = status
    return out


def staged(module: str) -> Path:
    """The staging folder of one module."""
    return WORK / module.replace("/", "_").removesuffix(".py")


def run_module(module: str, tests: list[str], jobs: int, keep: bool,
               report_only: bool = False, budget: float | None = None) -> dict:
    """Mutate one module (or, ``report_only``, read its last run); returns its counts and
    its survivors' diffs."""
    if report_only:
        work = staged(module)
        if not work.exists():
            raise SystemExit(f"{module}: no previous run in {work}")
    else:
        work = stage(module, tests, keep)
        mutmut(work, "run", "--max-children", str(jobs), *SCOPE.get(module, []), budget=budget)
    st = statuses(work)
    if module in SCOPE:
        st = {n: v for n, v in st.items()
              if any(fnmatch.fnmatchcase(n, pat) for pat in SCOPE[module])}
    not_run = sum(v == NOT_RUN for v in st.values())
    st = {n: v for n, v in st.items() if v != NOT_RUN}
    survivors = {n: mutmut(work, "show", n) for n, s in sorted(st.items()) if s not in KILLED}
    return {"module": module, "total": len(st), "not_run": not_run,
            "killed": sum(s in KILLED for s in st.values()),
            "equivalent": sum(n in EQUIVALENT for n in survivors),
            "statuses": st, "survivors": survivors}


def report(results: list[dict]) -> str:
    """The score table and the survivors, as Markdown."""
    lines = ["| module | mutants run | not run (budget) | killed | survived, argued equivalent |"
             " survived, unexplained | killed / run | score |",
             "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    tot = {"total": 0, "killed": 0, "equivalent": 0, "not_run": 0}
    for r in results:
        unexplained = r["total"] - r["killed"] - r["equivalent"]
        denom = r["total"] - r["equivalent"]
        score = f"{100.0 * r['killed'] / denom:.1f} %" if denom else "–"
        raw = f"{100.0 * r['killed'] / r['total']:.1f} %" if r["total"] else "–"
        scoped = " (force and energy code)" if r["module"] in SCOPE else ""
        lines.append(f"| `{r['module']}`{scoped} | {r['total']} | {r.get('not_run', 0)} |"
                     f" {r['killed']} | {r['equivalent']} | {unexplained} | {raw} | {score} |")
        for k in tot:
            tot[k] += r.get(k, 0)
    denom = tot["total"] - tot["equivalent"]
    # no mutant run is no score (not 100 %): a session that ran nothing has checked nothing
    score = f"{100.0 * tot['killed'] / denom:.1f} %" if denom else "–"
    raw = f"{100.0 * tot['killed'] / tot['total']:.1f} %" if tot["total"] else "–"
    lines.append(f"| **all** | {tot['total']} | {tot['not_run']} | {tot['killed']} |"
                 f" {tot['equivalent']} | {denom - tot['killed']} | {raw} | {score} |")
    lines += ["", "Survivors:", ""]
    for r in results:
        for name, diff in r["survivors"].items():
            why = EQUIVALENT.get(name, "UNEXPLAINED: kill it with a test or argue it")
            lines.append(f"- `{name}` ({r['statuses'][name]}): {why}")
            lines += ["  ```diff"] + ["  " + d for d in diff.splitlines()
                                       if d.startswith(("+", "-")) and
                                       not d.startswith(("+++", "---"))] + ["  ```"]
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("modules", nargs="*", help="modules to mutate (default: all of MODULE_TESTS)")
    ap.add_argument("--jobs", type=int, default=int(os.environ.get("MUTATE_JOBS", "1")),
                    help="mutmut workers (default 1, or $MUTATE_JOBS)")
    ap.add_argument("--keep", action="store_true",
                    help="reuse the staged sessions' cached results (default: start afresh)")
    ap.add_argument("--budget", type=float, default=None,
                    help="stop each session after this many seconds; mutants not reached are "
                         "reported as not run, outside the score")
    ap.add_argument("--report-only", action="store_true",
                    help="no run: rebuild the report from the last run's staged results")
    args = ap.parse_args(argv)
    modules = args.modules or list(MODULE_TESTS)
    unknown = [m for m in modules if m not in MODULE_TESTS]
    if unknown:
        ap.error(f"not in MODULE_TESTS: {unknown}")
    results = []
    for m in modules:
        verb = "reading" if args.report_only else "mutating"
        print(f"{verb} {m} against {' '.join(MODULE_TESTS[m])}", flush=True)
        r = run_module(m, MODULE_TESTS[m], args.jobs, args.keep, args.report_only,
                       args.budget)
        print(f"  {r['killed']}/{r['total']} killed, {len(r['survivors'])} survived", flush=True)
        results.append(r)
    text = report(results)
    (WORK / "report.md").write_text(text)
    print(text)
    unexplained = sum(len(r["survivors"]) - r["equivalent"] for r in results)
    return 1 if unexplained else 0


if __name__ == "__main__":
    raise SystemExit(main())
