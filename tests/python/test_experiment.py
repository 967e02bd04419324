"""load_experiment, run, check, overrides and plugins against the command on the same
experiments: the same documents, with numpy arrays for the numbers."""

import json
import re
import subprocess
import sys

import numpy
import pytest

import reachgrasp
from command import EX2, SOURCE, plain, python_environment, run_command

SPHERE = SOURCE / "experiments" / "3d" / "sphere_free_fingertips.ini"


def written_result(experiment, out, *args):
    completed = run_command("run", experiment, "--out", out, *args)
    assert completed.returncode in (0, 1), completed.stderr
    return json.loads((out / "result.json").read_text())


def test_the_readme_command_prints_found():
    code = ("import reachgrasp; r = reachgrasp.load_experiment('experiments/paper/ex2_trapezium_open6.1.ini').run(); "
            "print(r.status)")
    completed = subprocess.run([sys.executable, "-c", code], cwd=SOURCE, env=python_environment(), capture_output=True,
                               text=True)
    assert completed.stdout == "found\n", completed.stderr


@pytest.mark.parametrize("experiment", [EX2, SPHERE], ids=["planar", "3d"])
def test_run_gives_the_result_json_the_command_writes(experiment, tmp_path):
    result = reachgrasp.load_experiment(experiment).run()
    expected = written_result(experiment, tmp_path)
    got = plain(result)
    # Runs are reproducible but for their times.
    assert got.keys() == expected.keys()
    assert got.pop("timing").keys() == expected.pop("timing").keys()
    assert got == expected


def test_a_planar_result_has_arrays_of_the_object_and_the_walk():
    result = reachgrasp.load_experiment(EX2).run()
    assert result.status == "found" and result.grasp.reachable
    points, normals = result.object.points, result.object.normals
    assert points.shape == normals.shape == (200, 2) and points.dtype == numpy.float64
    assert numpy.allclose(numpy.linalg.norm(normals, axis=1), 1.0)
    contacts = result.grasp.contacts
    assert contacts.dtype == numpy.int64 and contacts.shape == (2,)
    # The hand's fingertips touch the contacts, at most L = 6.1 apart.
    assert numpy.linalg.norm(points[contacts[0]] - points[contacts[1]]) <= 6.1
    assert numpy.allclose(result.grasp.hand.fingertips[:, :2], points[contacts], atol=1e-9)
    assert result.search.starts.tolist() == [[66, 197]]
    assert len(result.search.icrs) == result.search.iterations > 1
    for icrs in result.search.icrs:
        assert icrs.seed.shape == (2,) and icrs.regions.shape == (2, 2) and icrs.regions.dtype == numpy.int64
        assert ((0 <= icrs.regions) & (icrs.regions < 200)).all()


def test_a_3d_result_has_arrays_of_the_mesh_and_region_records():
    result = reachgrasp.load_experiment(SPHERE).run()
    assert result.object.dimension == 3
    n = len(result.object.points)
    assert result.object.points.shape == result.object.normals.shape == result.object.tangents.shape == (n, 3)
    faces = result.object.faces
    assert faces.dtype == numpy.int64 and faces.shape[1] == 3 and faces.max() == n - 1
    fingers = len(result.grasp.fingers)
    assert result.grasp.contacts.shape == (fingers,) and result.grasp.hand.fingertips.shape == (fingers, 3)
    for icrs in result.search.icrs:
        assert len(icrs.regions) == fingers
        for region in icrs.regions:
            assert isinstance(region, reachgrasp.Record) and region.members.dtype == numpy.int64
            assert set(region.representatives) <= set(region.members)


def test_check_gives_the_report_of_the_command():
    experiment = reachgrasp.load_experiment(EX2)
    contacts = experiment.run().grasp.contacts
    report = experiment.check(contacts)
    command = run_command("check", EX2, "--contacts", ",".join(map(str, contacts)))
    assert command.returncode == 0, command.stderr
    assert plain(report) == json.loads(command.stdout)
    assert report.force_closure and report.reachable and report.ik_status == "solved"
    assert report.contacts.tolist() == contacts.tolist()
    # The start, 10 apart: force closure, out of the hand's reach; as the command's text.
    start = experiment.check("66,197")
    assert start.force_closure and not start.reachable and start.cost > 3.0


def test_an_override_changes_the_configuration_and_the_outcome(tmp_path):
    assert reachgrasp.load_experiment(EX2).config.hand.max_opening == 6.1
    overrides = {"hand.max_opening": 3.5, "output.figure": False}
    narrow = reachgrasp.load_experiment(EX2, overrides)
    assert narrow.config.hand.max_opening == 3.5 and narrow.config.output.figure is False
    result = narrow.run()
    # The legs are never less than 4 apart, the parallel edges 8.
    assert result.status == "not_found" and result.search.termination == "exhausted"
    expected = written_result(EX2, tmp_path, "--set", "hand.max_opening=3.5", "--set", "output.figure=false")
    assert expected["status"] == "not_found"
    assert plain(result.config) == expected["config"]
    assert plain(result.search) == expected["search"]


def test_a_run_with_a_validator_returns_its_judgement_as_the_command_writes_it(tmp_path):
    gripper = SOURCE / "experiments" / "3d" / "box_gripper.ini"
    result = reachgrasp.load_experiment(gripper, {"validate.plugin": "mujoco"}).run()
    assert result.validation.status == "held"
    assert [d.name for d in result.validation.directions] == ["+x", "-x", "+y", "-y", "+z", "-z"]
    expected = written_result(gripper, tmp_path, "--set", "validate.plugin=mujoco")
    assert plain(result.validation) == expected["validation"]


def test_plugins_are_those_the_command_lists():
    listed = reachgrasp.plugins()
    command = run_command("plugins")
    assert command.returncode == 0, command.stderr
    section = {"validator": "validate"}  # the command shows each plugin as its section
    assert [(section.get(p.kind, p.kind), p.name) for p in listed] == re.findall(
        r"^\[(\w+)\] plugin = (\S+)$", command.stdout, re.M)
    for plugin in listed:
        assert f"  {plugin.description}\n  library: {plugin.library}\n" in command.stdout
        assert not plugin.capabilities or f"  capabilities: {plugin.capabilities}\n" in command.stdout
        for option in plugin.options:
            assert f"\n    {option.key} =" in command.stdout
    assert {"two_finger_opening", "qhull", "facet_enumeration", "grid", "closed_form"} <= {p.name for p in listed}


def test_plugin_defaults_are_the_configuration_of_an_experiment_that_sets_none(tmp_path):
    file = tmp_path / "minimal.ini"
    file.write_text("[object]\nshape = rectangle\n[hand]\nplugin = two_finger_opening\n")
    config = reachgrasp.load_experiment(file).config
    listed = {(p.kind, p.name): p for p in reachgrasp.plugins()}
    for kind in ("hand", "fc_test", "sampler", "ik"):
        section = dict(vars(config[kind]))
        plugin = listed[kind, section.pop("plugin")]
        assert {option.key: option.default for option in plugin.options} == section, kind
