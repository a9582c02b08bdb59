"""Meshes as numpy arrays: shapes, units, validation, files."""

import numpy as np
import pytest

import erythro


def test_sphere_positions_and_triangles():
    m = erythro.sphere(482, "3.3um")
    assert m.dim == 3 and m.n == 482
    x = m.positions
    assert x.shape == (482, 3) and x.dtype == np.float64
    assert np.allclose(np.linalg.norm(x, axis=1), 3.3)
    t = m.triangles
    assert t.shape == (2 * 482 - 4, 3)  # a closed genus-0 triangulation: T = 2V - 4
    assert t.min() == 0 and t.max() == 481
    # Outward orientation: every triangle's normal points away from the centre.
    a, b, c = x[t[:, 0]], x[t[:, 1]], x[t[:, 2]]
    assert np.all(np.einsum("ij,ij->i", np.cross(b - a, c - a), a + b + c) > 0)
    assert np.allclose(erythro.sphere(482, 3.3).positions, x)


def test_ring_is_2d():
    r = erythro.ring(100, "4um")
    assert r.dim == 2 and r.positions.shape == (100, 2) and r.triangles is None
    assert np.allclose(np.linalg.norm(r.positions, axis=1), 4.0)


def test_bad_counts_and_lengths_are_refused():
    with pytest.raises(erythro.InputError) as e:
        erythro.sphere(483)
    assert e.value.field == "n" and "482" in e.value.allowed
    with pytest.raises(erythro.InputError) as e:
        erythro.sphere(482, "3.3")  # no unit
    assert e.value.field == "radius"
    with pytest.raises(erythro.InputError):
        erythro.sphere(482, "3.3 kg")
    with pytest.raises(erythro.InputError):
        erythro.ring(2)


def test_with_positions_checks_shape_and_finiteness():
    m = erythro.sphere(122)
    x = m.positions * 1.1
    assert np.allclose(m.with_positions(x).positions, x)
    assert np.allclose(m.with_positions(x.ravel()).positions, x)  # flat (3N,) too
    with pytest.raises(erythro.InputError) as e:
        m.with_positions(x[:-1])
    assert e.value.field == "positions" and "(122, 3)" in e.value.allowed
    bad = x.copy()
    bad[7, 1] = np.nan
    with pytest.raises(erythro.InputError) as e:
        m.with_positions(bad)
    assert "NaN" in e.value.value and "particle 7" in e.value.value
    with pytest.raises(erythro.InputError) as e:
        m.with_positions([["a", "b", "c"]] * 122)
    assert e.value.field == "positions" and "list" in e.value.value


def test_vtp_round_trip(tmp_path):
    m = erythro.sphere(122)
    x = m.positions * np.array([1.0, 1.0, 0.5])
    path = str(tmp_path / "s.vtp")
    m.with_positions(x).write(path)
    back = erythro.read_mesh(path)
    assert back.n == 122
    assert np.allclose(back.positions, x, atol=1e-9)
    assert np.array_equal(back.triangles, m.triangles)
    with pytest.raises(erythro.InputError):
        m.write(str(tmp_path / "s.txt"))
    with pytest.raises(erythro.Error):
        erythro.read_mesh(str(tmp_path / "missing.vtp"))


def test_refine_3d():
    m = erythro.refine(erythro.sphere(122))
    assert m.n == 122 + 3 * 120  # every edge gets a vertex: N + E, E = 3(N - 2)
