"""Bad input raises reachgrasp.Error (a ValueError) whose message is the one the command
prints for the same mistake, after "error: "."""

import pytest

import reachgrasp
from command import EX2, error_message, run_command

BAD_KEY = """[object]
shape = rectangle
[hand]
plugin = two_finger_opening
max_openin = 6
"""

# (file, overrides as Python gives them, the same as --set arguments)
MISTAKES = {
    "no such file": ("absent.ini", {}, []),
    "unknown key": ("bad_key.ini", {}, []),
    "value of the wrong type": (EX2, {"hand.max_opening": "wide"}, ["hand.max_opening=wide"]),
    "value out of range": (EX2, {"search.quality_ratio": 2}, ["search.quality_ratio=2"]),
    "override without a section": (EX2, {"max_opening": 2}, ["max_opening=2"]),
    "override of an unknown section": (EX2, {"arm.reach": 1}, ["arm.reach=1"]),
    "unknown plugin": (EX2, {"fc_test.plugin": "qhul"}, ["fc_test.plugin=qhul"]),
}


@pytest.mark.parametrize("mistake", MISTAKES)
def test_loading_refuses_with_the_message_of_the_command(mistake, tmp_path):
    file, overrides, settings = MISTAKES[mistake]
    file = tmp_path / file if isinstance(file, str) else file
    if file.name == "bad_key.ini":
        file.write_text(BAD_KEY)
    with pytest.raises(reachgrasp.Error) as refused:
        reachgrasp.load_experiment(file, overrides)
    set_arguments = [argument for setting in settings for argument in ("--set", setting)]
    expected = error_message(run_command("run", file, *set_arguments, "--out", tmp_path / "out"))
    assert str(refused.value) == expected
    assert isinstance(refused.value, ValueError)
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("contacts", [[1, 2, 3], [66, 200], "66,,197", "66,-1"])
def test_check_refuses_contacts_with_the_message_of_the_command(contacts):
    experiment = reachgrasp.load_experiment(EX2)
    with pytest.raises(reachgrasp.Error) as refused:
        experiment.check(contacts)
    text = contacts if isinstance(contacts, str) else ",".join(map(str, contacts))
    assert str(refused.value) == error_message(run_command("check", EX2, "--contacts", text))


def test_python_values_that_no_experiment_key_takes_are_type_errors():
    with pytest.raises(TypeError, match=r"overrides\['search.start'\]: expected a str, a number or a bool, got list"):
        reachgrasp.load_experiment(EX2, {"search.start": [66, 197]})
    with pytest.raises(TypeError):
        reachgrasp.load_experiment(EX2).check([66.0, 197.0])
