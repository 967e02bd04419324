"""A search releases the GIL, and Ctrl-C (SIGINT) stops it at once with KeyboardInterrupt,
leaving the process and the experiment usable."""

import json
import signal
import subprocess
import sys
import threading
import time

import reachgrasp
from command import EX2, EX4, python_environment

# The SAH on the ellipse with tolerances no configuration meets: it walks and restarts
# until its time limit (the command's interrupt test uses the same).
ENDLESS = {"search.reach_tolerance": 1e-9, "search.finger_tolerance": 1e-9, "search.max_starts": 100000000,
           "search.max_iterations": 100000000, "search.max_evaluations": 100000000}

# Runs a search of 60 s, which the parent interrupts; then a search and a check in the
# same process, the check on the interrupted experiment and on a fresh one.
CHILD = """
import json, sys
import reachgrasp
endless, ex2 = json.loads(sys.argv[1]), sys.argv[2]
experiment = reachgrasp.load_experiment(endless["file"], endless["overrides"])
print("searching", flush=True)
try:
    experiment.run()
    print("not interrupted", flush=True)
except KeyboardInterrupt:
    print("KeyboardInterrupt", flush=True)
print(reachgrasp.load_experiment(ex2).run().status)
fresh = reachgrasp.load_experiment(endless["file"], endless["overrides"])
ik = [e.check("0,250,500,750").ik for e in (experiment, fresh)]
print(json.dumps([(i.status, i.cost, i.iterations) for i in ik]))
"""


def test_ctrl_c_stops_a_search_promptly_and_the_process_goes_on():
    endless = {"file": str(EX4), "overrides": dict(ENDLESS, **{"search.max_seconds": 60})}
    child = subprocess.Popen([sys.executable, "-c", CHILD, json.dumps(endless), str(EX2)], env=python_environment(),
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert child.stdout.readline() == "searching\n"
        time.sleep(1.0)  # well into the search
        sent = time.monotonic()
        child.send_signal(signal.SIGINT)
        line = child.stdout.readline()
        waited = time.monotonic() - sent
        out, err = child.communicate(timeout=120)
    finally:
        child.kill()
    assert line == "KeyboardInterrupt\n", err
    # Signals are polled every 20 ms, and the search's IK asks for the stop at each
    # iteration: it ends within a fraction of a second. The bound is only far below the
    # search's 60 s, so that a loaded machine cannot fail it.
    assert waited < 30.0
    found, checks = out.splitlines()
    assert found == "found", err
    # The interrupted experiment's check is a fresh one's: its interrupt flag was cleared.
    first, second = json.loads(checks)
    assert first == second
    assert child.returncode == 0, err


def test_a_search_lets_other_threads_run():
    experiment = reachgrasp.load_experiment(EX4, dict(ENDLESS, **{"search.max_seconds": 1}))
    results = []
    search = threading.Thread(target=lambda: results.append(experiment.run()))
    ticks = 0
    search.start()
    while search.is_alive():
        ticks += 1
        time.sleep(0.005)
    assert results[0].search.termination == "time_limit"
    # About 200 in the search's second; one or two if it held the GIL.
    assert ticks > 10
