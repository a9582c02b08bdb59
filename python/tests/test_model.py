"""The energy model and the minimisers through Python."""

import math
import signal
import threading
import time

import numpy as np
import pytest

import erythro


def perturbed(m, amplitude=0.05, seed=3):
    rng = np.random.default_rng(seed)
    x = m.positions
    return x * (1 + amplitude * rng.uniform(-1, 1, size=(m.n, 1))) * np.array([1.0, 0.9, 0.7])[: m.dim]


def test_reference_state_has_no_stretch_or_area_energy():
    m = erythro.Model("T3.3", n=122)
    e = m.term_energies()
    assert e["stretch"] == 0.0 and e["local_area"] == 0.0
    assert m.energy() == pytest.approx(sum(e.values()), rel=1e-14)


@pytest.mark.parametrize("preset,n", [("T3.3", 122), ("T4.1-2D", 60)])
def test_gradient_matches_central_differences(preset, n):
    m = erythro.Model(preset, n=n)
    x = perturbed(m.mesh)
    g = m.gradient(x)
    assert g.shape == x.shape
    rng = np.random.default_rng(0)
    h = 1e-6
    for _ in range(12):
        i, d = rng.integers(m.n), rng.integers(m.dim)
        xp, xm = x.copy(), x.copy()
        xp[i, d] += h
        xm[i, d] -= h
        fd = (m.energy(xp) - m.energy(xm)) / (2 * h)
        assert fd == pytest.approx(g[i, d], rel=2e-5, abs=1e-6 * np.abs(g).max())
    e, g2 = m.energy_and_gradient(x)
    assert e == m.energy(x) and np.array_equal(g, g2)


def test_rigid_motions_leave_the_energy_and_give_no_net_force():
    m = erythro.Model("T3.3", n=122)
    x = perturbed(m.mesh)
    e = m.energy(x)
    c, s = math.cos(0.7), math.sin(0.7)
    rot = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    assert m.energy(x @ rot.T + np.array([1.0, -2.0, 0.5])) == pytest.approx(e, rel=1e-11)
    g = m.gradient(x)
    scale = np.abs(g).sum()
    assert np.abs(g.sum(axis=0)).max() < 1e-10 * scale  # net force
    assert np.abs(np.cross(x, g).sum(axis=0)).max() < 1e-10 * scale * np.abs(x).max()  # net torque


def test_bad_positions_are_refused():
    m = erythro.Model("T3.3", n=122)
    with pytest.raises(erythro.InputError) as e:
        m.energy(np.zeros((121, 3)))
    assert e.value.field == "x" and "(122, 3)" in e.value.allowed
    x = m.mesh.positions
    x[0, 0] = np.inf
    with pytest.raises(erythro.InputError):
        m.gradient(x)
    with pytest.raises(erythro.InputError) as e:
        m.energy("not positions")
    assert e.value.field == "x" and "str" in e.value.value
    with pytest.raises(erythro.InputError) as e:
        erythro.Model("T3.3", erythro.ring(40))
    assert e.value.field == "mesh"
    with pytest.raises(erythro.InputError):
        erythro.Model("T3.3", erythro.sphere(122), n=482)


def test_minimize_converges_from_a_perturbed_sphere_with_each_minimizer():
    m = erythro.Model("T3.3", n=122)
    x0 = m.mesh.positions * (1 + 0.01 * np.random.default_rng(1).uniform(-1, 1, size=(122, 1)))
    for kind in ("lbfgs", "newton", "fire", "lbfgs-newton"):
        x, s = erythro.minimize(m, x0, minimizer=kind, max_iterations=400000)
        assert s["converged"], (kind, s["message"])
        assert s["minimizer"] == kind
        assert m.max_force(x) < s["force_tolerance_pN"]
        assert s["energy_J"] == pytest.approx(m.energy(x) * 1e-18, rel=1e-12)
        assert set(s["term_energy_J"]) == set(m.terms)


def test_callback_sees_progress_and_can_stop():
    m = erythro.Model("T3.3", n=122)
    x0 = m.mesh.positions * (1 + 0.01 * np.random.default_rng(1).uniform(-1, 1, size=(122, 1)))
    seen = []

    def cb(p):
        seen.append(p["iteration"])
        assert p["x"].shape == (122, 3)
        return len(seen) < 3

    _, s = erythro.minimize(m, x0, callback=cb, callback_every=10)
    assert s["termination"] == "cancelled" and not s["converged"]
    assert seen == [10, 20, 30]


def test_an_exception_in_the_callback_stops_the_run_and_is_raised():
    m = erythro.Model("T3.3", n=122)

    class Stop(Exception):
        pass

    def cb(p):
        raise Stop("from the callback")

    with pytest.raises(Stop):
        erythro.minimize(m, perturbed(m.mesh), callback=cb, callback_every=5)


def test_bad_options_are_refused():
    m = erythro.Model("T3.3", n=122)
    with pytest.raises(erythro.InputError) as e:
        erythro.minimize(m, minimizer="bfgs")
    assert e.value.field == "minimizer" and "lbfgs" in e.value.allowed
    with pytest.raises(erythro.InputError):
        erythro.minimize(m, force_tolerance=-1)
    with pytest.raises(erythro.InputError):
        erythro.minimize(m, max_iterations=0)
    with pytest.raises(erythro.InputError):
        erythro.minimize(m, callback=42)


def interrupt_after(seconds):
    t = threading.Timer(seconds, lambda: signal.pthread_kill(threading.main_thread().ident, signal.SIGINT))
    t.start()
    return t


def test_ctrl_c_stops_a_long_minimisation_and_the_next_one_runs():
    m = erythro.Model("T3.3", n=7682)
    x0 = perturbed(m.mesh, 0.01)
    t0 = time.monotonic()
    timer = interrupt_after(0.5)
    with pytest.raises(KeyboardInterrupt):
        erythro.minimize(m, x0, force_tolerance=1e-12)
    timer.join()
    assert time.monotonic() - t0 < 10  # it stopped, not finished (a 7682 rest from the sphere takes far longer)
    _, s = erythro.minimize(erythro.Model("T3.3", n=122), max_iterations=5)
    assert s["termination"] != "cancelled"
