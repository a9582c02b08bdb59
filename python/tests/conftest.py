"""Shared fixtures: the erythro CLI beside the package (ctest sets ERYTHRO_CLI), for comparisons."""

import os
import pathlib

import pytest

import erythro


@pytest.fixture(scope="session")
def cli() -> str:
    path = os.environ.get("ERYTHRO_CLI")
    if not path:  # build/<preset>/python/erythro/_erythro*.so -> build/<preset>/erythro
        path = str(pathlib.Path(erythro._erythro.__file__).resolve().parents[2] / "erythro")
    if not os.path.exists(path):
        pytest.fail(f"the erythro executable is not at {path} (set ERYTHRO_CLI)")
    return path
