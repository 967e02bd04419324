# %% [markdown]
# # The paper's Example 2 from Python
#
# The trapezium of §4.1, Example 2 (Fig. 5), held by the two-finger hand of opening
# L = 6.1: the search walks up the legs, box by box, from a start near the wide end to a
# reachable grasp near the narrow end. A script whose `# %%` comments are cells (VS Code,
# Jupytext); from the repository, after the build:
#
#     PYTHONPATH=build/python python3 examples/python/ex2.py
#
# It draws the walk with matplotlib where that is installed, into ex2.png in the working
# directory.

# %%
import pathlib
import statistics

import numpy

import reachgrasp

# The experiments beside this file's folder: the repository's, or share/reachgrasp's once
# installed (in a notebook, which has no __file__, name the folder).
experiments = pathlib.Path(__file__).resolve().parents[2] / "experiments"
ex2 = experiments / "paper" / "ex2_trapezium_open6.1.ini"
result = reachgrasp.load_experiment(ex2).run()
print(f"ex2: {result.status}, contacts {result.grasp.contacts.tolist()}, R = {result.grasp.cost:.3g}, "
      f"{len(result.search.icrs)} ICRS, {result.search.evaluations} cost evaluations")

# %% [markdown]
# ## The walk
# The contour (`object.points`, N × 2, centred), each ICRS's regions (`[lo, hi]`: contact
# indices from lo forward to hi, wrapping past N − 1), a colour per finger, and the grasp
# found.

# %%
try:
    import matplotlib.pyplot as plt
except ImportError:
    plt = None
    print("matplotlib is not installed: no figure")

if plt is not None:
    points = result.object.points
    n = len(points)
    figure, axes = plt.subplots(figsize=(5, 5))
    axes.plot(*numpy.vstack([points, points[:1]]).T, color="0.6", linewidth=1)
    for icrs in result.search.icrs:
        for finger, (lo, hi) in enumerate(icrs.regions):
            members = numpy.arange(lo, hi + 1 if lo <= hi else hi + 1 + n) % n
            axes.plot(*points[members].T, color=f"C{finger}", linewidth=4, alpha=0.25)
    axes.plot(*points[result.grasp.contacts].T, "ko--", label=f"grasp {result.grasp.contacts.tolist()}")
    axes.set_aspect("equal")
    axes.set_title(f"ex2: {result.status} after {len(result.search.icrs)} ICRS")
    axes.legend(loc="lower center")
    figure.savefig("ex2.png", dpi=120)
    print("wrote ex2.png")

# %% [markdown]
# ## Two FC tests over seeds
# With `search.start = random` each seed starts from another force-closure grasp (the
# best ε of 100 random ones). The `fc_test` plugin decides whether a start is force
# closure: `qhull` builds the wrench hull, `facet_enumeration` the planar hull by its
# supporting planes (`reachgrasp.plugins()` lists both). They must agree on every grasp;
# their cost shows in the start selection's time.

# %%
seeds = range(1, 6)
tests = ("qhull", "facet_enumeration")
runs = {}
for fc_test in tests:
    for seed in seeds:
        run = reachgrasp.load_experiment(ex2, {"fc_test.plugin": fc_test, "search.seed": seed,
                                               "search.start": "random"}).run()
        runs[fc_test, seed] = run
        print(f"{fc_test:>17} seed {seed}: {run.status:9} {len(run.search.icrs):3} ICRS, "
              f"start selection {run.timing.start_selection * 1e3:6.3f} ms, contacts {run.grasp.contacts.tolist()}")
for fc_test in tests:
    found = sum(runs[fc_test, seed].status == "found" for seed in seeds)
    median = statistics.median(runs[fc_test, seed].timing.start_selection for seed in seeds)
    print(f"{fc_test:>17}: found {found} of {len(seeds)}, median start selection {median * 1e3:.3f} ms")
same = all(numpy.array_equal(runs[tests[0], seed].grasp.contacts, runs[tests[1], seed].grasp.contacts)
           for seed in seeds)
print("the two tests give the same grasp for every seed" if same else "the two tests give different grasps")
