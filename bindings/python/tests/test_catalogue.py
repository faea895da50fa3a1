"""The catalogue table: `gonio batch --format parquet`, gonio.batch and the Dask recipe agree row for row."""

from __future__ import annotations

import hashlib
import json
import subprocess
import sys
import warnings
from pathlib import Path

import pytest

pa = pytest.importorskip("pyarrow")
pq = pytest.importorskip("pyarrow.parquet")

import gonio  # noqa: E402
from conftest import FIXTURES  # noqa: E402

RECIPES = Path(__file__).resolve().parents[1] / "recipes"


def cli_parquet(gonio_bin, inputs, out, *extra):
    run = subprocess.run(
        [str(gonio_bin), "batch", "--format", "parquet", "-o", str(out), *extra, *map(str, inputs)],
        capture_output=True,
        text=True,
    )
    # Exit 1 when some files are refused; the table has their error rows.
    assert run.returncode in (0, 1), run.stderr
    return pq.read_table(out).sort_by("path")


@pytest.fixture(scope="module")
def corpus_root(corpus):
    return str(corpus[0].parents[1]) if corpus[0].parent.name in ("ies", "ldt") else str(corpus[0].parent)


def test_cli_parquet_equals_gonio_batch_on_corpus(gonio_bin, corpus_root, tmp_path):
    cli = cli_parquet(gonio_bin, [corpus_root], tmp_path / "c.parquet")
    py = gonio.batch([corpus_root]).sort_by("path")
    assert cli.schema.equals(py.schema, check_metadata=False)
    assert cli.equals(py)
    assert cli.num_rows == len(gonio.find_files([corpus_root]))


def test_find_files_is_gonio_batch_order_and_choice(gonio_bin, tmp_path):
    # A subfolder "b/" sorts before the file "b.ies" beside it; upper case
    # before lower; .tm33.xml counts, other .xml, ".ies" alone and .txt do not.
    src = (FIXTURES / "downlight.ies").read_bytes()
    for name in ["b.ies", "b/c.ldt", "b/a/z.IES", "a.ies", "B.LDT", "x.tm33.xml", "other.xml",
                 ".ies", "notes.txt", "deep/er/one.eul"]:
        path = tmp_path / "cat" / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(src)
    report = subprocess.run(
        [str(gonio_bin), "batch", "--format", "json", str(tmp_path / "cat")],
        capture_output=True,
        text=True,
    )
    order = [row["file"] for row in json.loads(report.stdout)]
    found = gonio.find_files([tmp_path / "cat"])
    assert found == order
    rel = [str(Path(p).relative_to(tmp_path / "cat")) for p in found]
    assert rel == ["B.LDT", "a.ies", "b/a/z.IES", "b/c.ldt", "b.ies", "deep/er/one.eul", "x.tm33.xml"]


def test_rows_match_the_files_and_the_json_report(gonio_bin, corpus_root, tmp_path):
    table = cli_parquet(gonio_bin, [corpus_root], tmp_path / "c.parquet")
    rows = {r["path"]: r for r in table.to_pylist()}
    report = subprocess.run(
        [str(gonio_bin), "batch", "--format", "json", corpus_root], capture_output=True, text=True
    )
    for j in json.loads(report.stdout):
        r = rows[j["file"]]
        assert r["total_lumens"] == j["total_lumens"]
        assert r["max_candela"] == j["max_candela"]
        assert r["lor"] == j["lor"]
        assert r["beam_angle_deg"] == j["beam_angle_deg"]
        assert (r["error"] is None) == (j["error"] is None)
        if j["warnings"] is not None:
            assert len(r["warnings"]) == j["warnings"]
    for path, r in rows.items():
        data = Path(path).read_bytes()
        assert r["sha256"] == hashlib.sha256(data).hexdigest()
        assert r["size_bytes"] == len(data)
        if r["error"] is None:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                s = gonio.read(path).summary()
            assert r["total_lumens"] == s["total_lumens"]
            assert r["field_angle_deg"] == s["field_angle_deg"]
            code = s["cie_flux_code"]
            assert [r[f"cie_n{i}"] for i in range(1, 6)] == (code or [None] * 5)


def test_long_table(gonio_bin, tmp_path):
    files = [FIXTURES / "downlight.ies"]
    cli_parquet(gonio_bin, files, tmp_path / "c.parquet", "--long-table", str(tmp_path / "l.parquet"))
    long = pq.read_table(tmp_path / "l.parquet")
    p = gonio.read(files[0])
    assert long.num_rows == p.candela.size
    assert long.column("candela").to_pylist() == p.candela.ravel().tolist()
    assert set(long.column("path").to_pylist()) == {str(files[0])}


def test_parquet_needs_an_output(gonio_bin):
    run = subprocess.run(
        [str(gonio_bin), "batch", "--format", "parquet", str(FIXTURES / "downlight.ies")],
        capture_output=True,
        text=True,
    )
    assert run.returncode != 0
    assert "-o" in run.stderr


def test_bad_files_are_error_rows(tmp_path):
    bad = tmp_path / "bad.ies"
    bad.write_text("not a photometric file\n")
    t = gonio.batch([bad, tmp_path / "missing.ldt"]).to_pylist()
    assert all(r["error"] for r in t)
    assert t[0]["sha256"] == hashlib.sha256(bad.read_bytes()).hexdigest()
    assert t[1]["sha256"] is None
    assert gonio.catalogue_row(bad)["error"]


def test_dask_recipe_equals_cli_row_for_row(gonio_bin, corpus_root, tmp_path):
    pytest.importorskip("dask.bag")
    sys.path.insert(0, str(RECIPES))
    try:
        import dask_catalogue
    finally:
        sys.path.remove(str(RECIPES))
    out = tmp_path / "dask.parquet"
    dask_catalogue.write_catalogue([corpus_root], str(out), partitions=7)
    recipe = pq.read_table(out).sort_by("path")
    cli = cli_parquet(gonio_bin, [corpus_root], tmp_path / "cli.parquet")
    assert recipe.schema.equals(cli.schema, check_metadata=False)
    assert recipe.num_rows == cli.num_rows
    assert recipe.to_pylist() == cli.to_pylist()
    # The command-line form of the recipe, as a user would run it.
    run = subprocess.run(
        [sys.executable, str(RECIPES / "dask_catalogue.py"), str(tmp_path / "cmd.parquet"), corpus_root,
         "--scheduler", "synchronous"],
        capture_output=True,
        text=True,
    )
    assert run.returncode == 0, run.stderr
    assert pq.read_table(tmp_path / "cmd.parquet").sort_by("path").equals(cli)
