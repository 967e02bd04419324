"""read_bench: a bench database written by the command, as pandas DataFrames."""

import sys

import numpy
import pytest

import reachgrasp
from command import EX1A, run_command

# The columns of `runs` (README, "Benchmarks").
RUN_COLUMNS = ["cell", "run", "seed", "experiment", "combination", "config", "status", "termination", "icrs", "evaluations",
               "ik_solves", "fc_calls", "cost", "epsilon", "seconds_total", "seconds_setup", "seconds_search",
               "seconds_start_selection", "seconds_icrs", "seconds_sampling", "seconds_cost", "hold"]


@pytest.fixture(scope="module")
def database(tmp_path_factory):
    """A bench of ex1a with two samplers, two runs each."""
    directory = tmp_path_factory.mktemp("bench")
    bench = directory / "samplers.ini"
    bench.write_text(f"experiment = {EX1A}\nruns = 2\nsampler.plugin = grid random\n")
    completed = run_command("bench", bench, "--out", directory / "out")
    assert completed.returncode == 0, completed.stderr
    return directory / "out" / "bench.db"


def test_the_runs_are_a_dataframe_in_cell_and_run_order(database):
    pytest.importorskip("pandas")
    runs = reachgrasp.read_bench(database)
    assert list(runs.columns) == RUN_COLUMNS
    assert list(zip(runs.cell, runs.run)) == [(0, 1), (0, 2), (1, 1), (1, 2)]
    assert list(runs.combination) == ["sampler.plugin=grid"] * 2 + ["sampler.plugin=random"] * 2
    assert (runs.experiment == "ex1a_rectangle_open6.1").all() and (runs.status == "found").all()
    assert runs.icrs.dtype == numpy.int64 and runs.seconds_search.dtype == numpy.float64
    assert (runs.seconds_total >= runs.seconds_search).all()


def test_the_header_and_skipped_tables(database):
    pytest.importorskip("pandas")
    header = reachgrasp.read_bench(database, "header")
    assert dict(zip(header.key, header.value))["runs_per_cell"] == "2"
    assert reachgrasp.read_bench(database, "skipped").empty
    with pytest.raises(ValueError, match="table 'cells': expected one of runs, header, skipped"):
        reachgrasp.read_bench(database, "cells")


def test_a_missing_database_is_named(tmp_path):
    pytest.importorskip("pandas")
    with pytest.raises(FileNotFoundError, match="absent.db: no such bench database"):
        reachgrasp.read_bench(tmp_path / "absent.db")
    assert not (tmp_path / "absent.db").exists()


def test_without_pandas_read_bench_says_it_needs_pandas(database, monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", None)  # `import pandas` raises ImportError
    with pytest.raises(ImportError, match=r"reachgrasp.read_bench needs pandas \(Debian: python3-pandas\)"):
        reachgrasp.read_bench(database)
