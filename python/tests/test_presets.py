"""Presets, model parameters and moduli as dicts with units; bad names are InputErrors."""

import subprocess

import pytest

import erythro


def test_preset_names_are_the_thesis_tables():
    names = erythro.preset_names()
    assert {"T3.3", "T4.1-3D", "T6.1", "T7.1-3D", "T3.2", "T4.1-2D"} <= set(names)


def test_preset_dict_has_provenance_and_units():
    p = erythro.preset("T3.3")
    assert p["dim"] == 3 and p["n"] == 482
    assert "Table 3.3" in p["title"] or "3.3" in p["provenance"]
    assert p["expected_shape"] == "biconcave oblate-axisymmetric"
    assert any(k.startswith("k_B") for k in p["model"])  # keys carry their units


def test_fitted_sets_carry_their_fit_and_published_ones_none(cli):
    assert erythro.preset("T3.3")["fit"] is None
    p = erythro.preset("E-rest-3D")
    fit = p["fit"]
    assert fit["calibration"] == "calibrations/erythro/rest-3d.toml"
    assert fit["n"] == 1922 and fit["chi2_per_dof"] >= 0
    # The same provenance as `erythro presets --show` prints.
    text = subprocess.run([cli, "presets", "--show", "E-rest-3D"], check=True, capture_output=True, text=True).stdout
    assert fit["calibration"] in text and fit["residuals"] in text and fit["held_back"] in text


def test_moduli_match_the_cli_presets_listing(cli):
    # `erythro presets` prints "mu = 779.4 uN/m, K_A = ... " from the same table N: an independent
    # formatting path of the same numbers.
    text = subprocess.run([cli, "presets"], check=True, capture_output=True, text=True).stdout
    block = text[text.index("T3.3 "):]
    line = next(l for l in block.splitlines() if "moduli at N=" in l)
    mu_cli = float(line.split("mu = ")[1].split()[0])
    m = erythro.moduli("T3.3")
    assert m["shear_modulus_uN_per_m"]["symbol"] == "mu"
    assert m["shear_modulus_uN_per_m"]["value"] == pytest.approx(mu_cli, rel=1e-3)


def test_unknown_preset_names_the_field_and_the_choices():
    with pytest.raises(erythro.InputError) as e:
        erythro.preset("T9.9")
    assert e.value.field == "preset" and e.value.value == "T9.9" and "T3.3" in e.value.allowed
    assert isinstance(e.value, ValueError)


def test_overrides_take_units_as_the_cli_does():
    p = erythro.model_parameters("T3.3", set={"k_B": "5.3e-15J/rad"})
    assert p["k_B_J_per_rad"] == pytest.approx(5.3e-15)
    with pytest.raises(erythro.InputError) as e:
        erythro.model_parameters("T3.3", set={"k_B": "5.3e-15"})
    assert "k_B" in e.value.field
    with pytest.raises(erythro.InputError):
        erythro.model_parameters("T3.3", set={"k_l": "1N/m"})  # a 2D key on a 3D preset
