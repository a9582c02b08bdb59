"""Energy models and minimisers (the compiled Model and minimize, with the CLI's spellings)."""

from __future__ import annotations

from typing import Any, Callable, Mapping, Optional, Sequence, Union

from . import _erythro

Settings = Union[None, Mapping[str, Any], Sequence[str]]


def _assignments(value: Settings, field: str) -> list:
    """{"k_B": "5e-15 J/rad"} or ["k_B=5e-15 J/rad"] -> ["k_B=5e-15 J/rad"] (the CLI's --set)."""
    if value is None:
        return []
    if isinstance(value, str):
        return [value]
    if isinstance(value, Mapping):
        out = []
        for k, v in value.items():
            if not isinstance(k, str):
                raise _input_error(field, repr(k), "string keys, e.g. {'k_B': '5.3e-15J/rad'}")
            out.append(f"{k}={_text(v)}")
        return out
    out = []
    for item in value:
        if not isinstance(item, str):
            raise _input_error(field, repr(item), "'KEY=VALUE' strings or a dict {KEY: VALUE}")
        out.append(item)
    return out


def _text(v: Any) -> str:
    """A value as the CLI reads it: strings as given, numbers in full precision."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)
    return str(v)


def _input_error(field: str, value: str, allowed: str) -> Exception:
    e = _erythro.InputError(f"invalid {field} = {value}: {allowed}")
    e.field, e.value, e.allowed = field, value, allowed
    return e


def Model(preset: str, mesh: Optional[_erythro.Mesh] = None, *, n: Optional[int] = None, set: Settings = None,
          scale: Settings = None, coefficients: Optional[str] = None) -> _erythro.Model:
    """The energy of `mesh` (default: the preset's initial sphere or circle of `n` particles) under a
    preset's parameters with the CLI's overrides: ``set={"k_B": "5.3e-15J/rad"}`` or
    ``set=["mu=6uN/m"]`` (``--set``), ``scale={"k_B": 0.1}`` (``--scale``), ``coefficients`` one of
    moduli (default), literal, thesis_transfer."""
    return _erythro.Model(preset, mesh, n or 0, _assignments(set, "set"), _assignments(scale, "scale"),
                          coefficients or "")


def model_parameters(preset: str, *, n: Optional[int] = None, set: Settings = None, scale: Settings = None,
                     coefficients: Optional[str] = None) -> dict:
    """A preset's parameters with overrides, with units (summary.json's 'model' block)."""
    return _erythro.model_parameters(preset, n or 0, _assignments(set, "set"), _assignments(scale, "scale"),
                                     coefficients or "")


def moduli(preset: str, *, n: Optional[int] = None, set: Settings = None, scale: Settings = None,
           coefficients: Optional[str] = None) -> dict:
    """The physical moduli (shear, area, bending, volume) of a preset's parameters with overrides."""
    return _erythro.moduli(preset, n or 0, _assignments(set, "set"), _assignments(scale, "scale"),
                           coefficients or "")


def minimize(model: _erythro.Model, x=None, *, minimizer: str = "lbfgs", force_tolerance: float = 1e-6,
             max_iterations: Optional[int] = None, max_evaluations: Optional[int] = None,
             max_wall_s: Optional[float] = None, callback: Optional[Callable[[dict], Any]] = None,
             callback_every: int = 200, lbfgs_memory: Optional[int] = None):
    """Minimises the model's energy from x ((N, dim) um; default the mesh's positions).

    Returns ``(x, summary)``: the minimised positions and a dict with termination, message,
    converged, iterations, evaluations, energy_J, max_force_pN, force_tolerance_pN, wall_s and
    term_energy_J. `minimizer`: lbfgs, fire, damped, newton or lbfgs-newton. The callback receives a dict
    (iteration, evaluations, energy [pN*um], max_force_pN, force_tolerance_pN, x) every
    `callback_every` iterations; returning False stops the run (termination "cancelled"), and an
    exception it raises stops the run and is raised here. Ctrl-C raises KeyboardInterrupt."""
    for name, value in (("max_iterations", max_iterations), ("max_evaluations", max_evaluations),
                        ("lbfgs_memory", lbfgs_memory)):
        if value is not None and (isinstance(value, bool) or not isinstance(value, int) or value < 1):
            raise _input_error(name, repr(value), "an integer >= 1 (or None for the default)")
    if max_wall_s is not None and not (max_wall_s >= 0):
        raise _input_error("max_wall_s", repr(max_wall_s), "a time >= 0 s (0 or None: no limit)")
    if isinstance(callback_every, bool) or not isinstance(callback_every, int) or callback_every < 1:
        raise _input_error("callback_every", repr(callback_every), "an integer >= 1")
    return _erythro.minimize(model, x, minimizer, float(force_tolerance), max_iterations or 0, max_evaluations or 0,
                             float(max_wall_s or 0.0), callback, callback_every, lbfgs_memory or 0)
