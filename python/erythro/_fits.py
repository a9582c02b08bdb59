"""Hertz-family fits of force-depth arrays (thesis Table 2.3, Ch. 5; src/analysis/hertz.cpp)."""

from __future__ import annotations

from typing import Optional, Sequence, Union

import numpy as np

from . import _erythro
from ._model import _input_error

_SPHERICAL = ("hertz", "dimitriadis", "dimitriadis_bonded", "dimitriadis_nonbonded")


def _array(a, field: str) -> np.ndarray:
    try:
        out = np.asarray(a, dtype=np.float64)
    except (TypeError, ValueError):
        raise _input_error(field, repr(a)[:60], "a 1-D array of numbers") from None
    if out.ndim != 1:
        raise _input_error(field, f"an array of shape {out.shape}", "a 1-D array")
    return out


def hertz_fit(depth_um, force_pN, models: Union[str, Sequence[str]] = "all", *, radius_um: float = 0.0,
              height_um: float = 0.0, half_angle_deg: float = 0.0, nu: float = 0.5, depth_min_um: float = 0.0,
              depth_max_um: Optional[float] = None):
    """Least-squares Young's modulus of Hertz-family models for a force-depth curve.

    depth_um, force_pN: 1-D arrays (depths finite, >= 0, strictly increasing). models: one name
    (returns its fit as a dict), a list of names, or "all" (every model the given geometry
    allows: the spherical ones with radius_um (Dimitriadis also height_um), the cone and pyramids
    with half_angle_deg; returns {name: fit}). Each fit: model, E_Pa, E_kPa, rms_pN,
    rms_relative, points, depth_min_um, depth_max_um and the geometry used."""
    d, f = _array(depth_um, "depth_um"), _array(force_pN, "force_pN")
    top = 1e300 if depth_max_um is None else float(depth_max_um)
    args = (float(radius_um), float(height_um), float(half_angle_deg), float(nu), float(depth_min_um), top)
    if isinstance(models, str) and models != "all":
        return _erythro.hertz_fit(models, d, f, *args)
    if models == "all":
        names = [m for m in _erythro.hertz_models()
                 if (m in _SPHERICAL and radius_um > 0 and (not m.startswith("dimitriadis") or height_um > 0))
                 or (m not in _SPHERICAL and half_angle_deg > 0)]
        if not names:
            raise _input_error("radius_um", repr(radius_um),
                               "a probe geometry: radius_um > 0 (sphere; with height_um for Dimitriadis) or "
                               "half_angle_deg > 0 (cone, pyramids)")
    else:
        names = list(models)
    return {m: _erythro.hertz_fit(m, d, f, *args) for m in names}


def hertz_force(model: str, depth_um, E_Pa: float, *, radius_um: float = 0.0, height_um: float = 0.0,
                half_angle_deg: float = 0.0, nu: float = 0.5) -> np.ndarray:
    """A Hertz-family model's force (pN) at the depths (um) for Young's modulus E_Pa (Pa)."""
    return _erythro.hertz_force(model, _array(depth_um, "depth_um"), float(E_Pa), float(radius_um),
                                float(height_um), float(half_angle_deg), float(nu))
