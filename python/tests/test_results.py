"""A sweep's results database read from Python."""

import pytest

import erythro

STUDY = """
[study]
name = "py"
scenario = "rest"
keep_outputs = false
[fixed]
preset = "T4.1-2D"
[vary]
n = [40, 60]
"""


def test_read_results_and_the_table(cli, tmp_path):
    (tmp_path / "study.toml").write_text(STUDY)
    db = erythro.sweep(tmp_path / "study.toml", jobs=1)
    assert db == str(tmp_path / "py.sqlite")
    rows = erythro.read_results(str(db), with_curves=True)
    assert [r["inputs"]["n"] for r in rows] in (["40", "60"], [40, 60])
    assert all(r["status"] == "ok" and r["summary"]["converged"] for r in rows)
    assert rows[0]["summary"]["n"] == 40 and "profile.csv" in rows[0]["curves"]
    table = erythro.results_table(str(db))
    assert len(table) == 2
    try:
        import pandas
    except ImportError:  # rows without pandas
        assert [row["status"] for row in table] == ["ok", "ok"]
    else:  # a DataFrame where Debian's python3-pandas is installed (the test suite installs it)
        assert isinstance(table, pandas.DataFrame)
        assert list(table["status"]) == ["ok", "ok"] and "in:n" in table.columns
    with pytest.raises(erythro.Error):
        erythro.read_results(str(tmp_path / "none.sqlite"))
    with pytest.raises(erythro.InputError):
        erythro.sweep(tmp_path / "none.toml")
