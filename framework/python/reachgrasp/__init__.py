"""reachgrasp from Python: experiments loaded, run and checked as the reachgrasp command
does it (README, "Python").

    import reachgrasp
    experiment = reachgrasp.load_experiment("experiments/paper/ex2_trapezium_open6.1.ini",
                                            {"hand.max_opening": 6.5})
    result = experiment.run()        # the fields of result.json
    result.status, result.grasp.contacts, result.object.points
    experiment.check([66, 197])      # the fields of `reachgrasp check`
    reachgrasp.plugins()             # what `reachgrasp plugins` lists
    reachgrasp.read_bench("bench/two_finger/bench.db")  # a bench's runs (pandas)

Results are the documents the command writes, made Python objects: a JSON object is a
Record (its keys as attributes, r.grasp.cost, or items, r["grasp"]["cost"]), a non-empty
list of numbers or a rectangular list of such lists is a numpy array (int64 when every
number is an integer; float64 otherwise, null as NaN), other lists are lists, null is
None. Bad input raises reachgrasp.Error with the command's message; Ctrl-C stops a
search or check and raises KeyboardInterrupt.
"""

import json
import numbers
import operator
import os
import pathlib
import sqlite3
import types
from contextlib import closing

import numpy

from ._reachgrasp import Error, LoadedExperiment, __version__
from ._reachgrasp import plugins as _plugins

Error.__module__ = __name__

__all__ = ["Error", "Experiment", "Record", "load_experiment", "plugins", "read_bench"]


class Record(types.SimpleNamespace):
    """A JSON object of a result: its keys as attributes, and as items for any key."""

    def __getitem__(self, key):
        return self.__dict__[key]

    def __contains__(self, key):
        return key in self.__dict__


def _is_number(value):
    return value is None or (isinstance(value, numbers.Real) and not isinstance(value, bool))


def _shape(value):
    """The shape of a non-empty rectangular nest of lists of numbers (null included), or None."""
    if not isinstance(value, list):
        return () if _is_number(value) else None
    shapes = {_shape(item) for item in value}
    if len(shapes) != 1 or None in shapes:
        return None
    return (len(value),) + shapes.pop()


def _numeric_array(items):
    """`items` as a numpy array when it is a non-empty rectangular nest of numbers, else None."""
    if _shape(items) is None:
        return None
    nest = numpy.array(items, dtype=object)
    if all(isinstance(v, numbers.Integral) for v in nest.flat):
        return nest.astype(numpy.int64)
    return numpy.array([numpy.nan if v is None else v for v in nest.flat], dtype=numpy.float64).reshape(nest.shape)


def _to_python(value):
    if isinstance(value, dict):
        return Record(**{key: _to_python(item) for key, item in value.items()})
    if isinstance(value, list):
        array = _numeric_array(value)
        return array if array is not None else [_to_python(item) for item in value]
    return value


def _override(key, value):
    """One --set argument, 'section.key=value', from a Python key and value."""
    if isinstance(value, bool):
        text = "true" if value else "false"
    elif isinstance(value, (str, numbers.Real)):
        text = str(value)
    else:
        raise TypeError(f"overrides[{key!r}]: expected a str, a number or a bool, got {type(value).__name__}")
    return f"{key}={text}"


class Experiment:
    """An experiment file read, validated, its plugins loaded and its object built."""

    def __init__(self, loaded):
        self._loaded = loaded

    @property
    def file(self):
        """The experiment file, as given."""
        return self._loaded.file

    @property
    def config(self):
        """The effective configuration, every key of every section (result.json's config)."""
        return _to_python(json.loads(self._loaded.config))

    def run(self):
        """Searches (`reachgrasp run`); returns result.json as a Record."""
        return _to_python(json.loads(self._loaded.run()))

    def check(self, contacts):
        """Evaluates one grasp (`reachgrasp check --contacts`): contact indices in finger order,
        a sequence of integers or the command's text 'i,j,...'."""
        if not isinstance(contacts, str):
            contacts = ",".join(str(operator.index(index)) for index in contacts)
        return _to_python(json.loads(self._loaded.check(contacts)))

    def __repr__(self):
        return f"reachgrasp.Experiment({self.file!r})"


def load_experiment(path, overrides=None, *, plugin_path=()):
    """Reads an experiment file as `reachgrasp run` does, with `overrides` {"section.key": value}
    applied as its --set section.key=value, in order; plugins are looked for in `plugin_path`
    (its --plugin-path), REACHGRASP_PLUGIN_PATH, then beside the framework's library."""
    settings = [_override(key, value) for key, value in (overrides or {}).items()]
    return Experiment(LoadedExperiment(os.fspath(path), settings, [os.fspath(d) for d in plugin_path]))


def plugins(*, plugin_path=()):
    """Every plugin found, as `reachgrasp plugins` lists it: kind, name, description, library,
    capabilities and options (key, default as an experiment file writes it, description)."""
    return [_to_python(plugin) for plugin in _plugins([os.fspath(d) for d in plugin_path])]


_BENCH_TABLES = {"runs": "ORDER BY cell, run", "header": "", "skipped": "ORDER BY cell"}


def read_bench(path, table="runs"):
    """A table of a `reachgrasp bench` database as a pandas DataFrame: "runs" (one row per run,
    in cell and run order), "header" or "skipped" (README, "Benchmarks", has the schema).
    Needs pandas (Debian: python3-pandas), which reachgrasp otherwise does not."""
    try:
        import pandas
    except ImportError as error:
        raise ImportError("reachgrasp.read_bench needs pandas (Debian: python3-pandas)") from error
    if table not in _BENCH_TABLES:
        raise ValueError(f"read_bench: table {table!r}: expected one of {', '.join(_BENCH_TABLES)}")
    file = pathlib.Path(path)
    if not file.is_file():
        raise FileNotFoundError(f"{file}: no such bench database")
    with closing(sqlite3.connect(f"{file.resolve().as_uri()}?mode=ro", uri=True)) as database:
        return pandas.read_sql_query(f"SELECT * FROM {table} {_BENCH_TABLES[table]}", database)
