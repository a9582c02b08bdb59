"""Hertz-family fits of numpy arrays against curves made from the closed forms."""

import math

import numpy as np
import pytest

import erythro


def test_hertz_recovers_the_modulus_of_its_own_curve():
    d = np.linspace(0, 0.2, 21)
    E, R, nu = 5000.0, 2.5, 0.5  # Pa, um
    f = 4.0 / 3.0 * E / (1 - nu**2) * math.sqrt(R) * d**1.5  # Hertz 1882, pN for Pa and um
    fit = erythro.hertz_fit(d, f, "hertz", radius_um=R)
    assert fit["E_Pa"] == pytest.approx(E, rel=1e-12) and fit["E_kPa"] == pytest.approx(5.0)
    assert fit["rms_pN"] < 1e-9 and fit["points"] == 21
    assert np.allclose(erythro.hertz_force("hertz", d, E, radius_um=R), f)


def test_cone_models_and_the_all_choice():
    d = np.linspace(0, 0.3, 16)
    E, a = 2000.0, 35.0
    f = 2 / math.pi * math.tan(math.radians(a)) * E / (1 - 0.25) * d**2  # Briscoe (Sneddon cone)
    fits = erythro.hertz_fit(d, f, "all", half_angle_deg=a)
    assert set(fits) == {"briscoe", "bilodeau", "rico", "rico_thesis"}
    assert fits["briscoe"]["E_Pa"] == pytest.approx(E, rel=1e-12)
    # A pyramid model reads the same curve with another constant: E scales by its inverse.
    assert fits["bilodeau"]["E_Pa"] == pytest.approx(E * (2 / math.pi) / 0.7453, rel=1e-12)


def test_bad_curves_are_refused():
    d = np.linspace(0, 0.2, 5)
    with pytest.raises(erythro.InputError) as e:
        erythro.hertz_fit(d, d[:-1], "hertz", radius_um=2)
    assert e.value.field == "force_pN"
    bad = d.copy()
    bad[2] = np.nan
    with pytest.raises(erythro.InputError):
        erythro.hertz_fit(bad, d, "hertz", radius_um=2)
    with pytest.raises(erythro.InputError) as e:
        erythro.hertz_fit(d, d, "hertz")  # no radius
    with pytest.raises(erythro.InputError):
        erythro.hertz_fit(d, d, "hurtz", radius_um=2)
    with pytest.raises(erythro.InputError):
        erythro.hertz_fit(np.zeros((3, 2)), d, "hertz", radius_um=2)
