"""The package installed into a fresh prefix runs from there: the extension finds the
framework's libraries by its RPATH and the framework its plugins beside itself, with no
environment but PYTHONPATH."""

import os
import re
import subprocess
import sys

from command import BUILD

SCRIPT = """
import sys
import reachgrasp
print(reachgrasp.__file__)
print(reachgrasp.load_experiment(sys.argv[1]).run().status)
for plugin in reachgrasp.plugins():
    print(plugin.library)
"""


def test_the_installed_package_finds_its_library_and_plugins(tmp_path):
    prefix = tmp_path / "prefix"
    cmake = os.environ.get("REACHGRASP_CMAKE", "cmake")
    installed = subprocess.run([cmake, "--install", str(BUILD), "--prefix", str(prefix)], capture_output=True, text=True)
    assert installed.returncode == 0, installed.stderr
    [package] = [init.parent for init in prefix.glob("lib*/**/reachgrasp/__init__.py")]
    [extension] = package.glob("_reachgrasp*.so")
    env = {key: value for key, value in os.environ.items() if key not in ("LD_LIBRARY_PATH", "REACHGRASP_PLUGIN_PATH")}
    env["PYTHONPATH"] = str(package.parent)

    libraries = subprocess.run(["ldd", str(extension)], env=env, capture_output=True, text=True).stdout
    assert "not found" not in libraries
    assert re.search(rf"libreachgrasp_app\.so\S* => {re.escape(str(prefix))}/", libraries), libraries

    ex2 = prefix / "share" / "reachgrasp" / "experiments" / "paper" / "ex2_trapezium_open6.1.ini"
    completed = subprocess.run([sys.executable, "-c", SCRIPT, str(ex2)], cwd=tmp_path, env=env, capture_output=True,
                               text=True)
    assert completed.returncode == 0, completed.stderr
    module, status, *plugins = completed.stdout.splitlines()
    assert module == str(package / "__init__.py")
    assert status == "found"
    assert len(plugins) > 10 and all(plugin.startswith(f"{prefix}/lib") for plugin in plugins), plugins
