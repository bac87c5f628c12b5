"""flake8 (.flake8: pyflakes and pycodestyle at 100 columns) finds nothing in the
repository's Python: every *.py file and every python script (tools/run-flake8)."""
import importlib.machinery
import importlib.util
import os
import subprocess
import sys

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def run_flake8(*files):
    return subprocess.run([sys.executable, os.path.join(TOP, "tools", "run-flake8")] + list(files),
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          timeout=300)


def test_the_code_is_flake8_clean():
    result = run_flake8()
    assert result.returncode == 0, result.stdout


def test_the_scripts_without_py_are_checked_too():
    """check_* and tools/* have no .py: they are found by their first line."""
    loader = importlib.machinery.SourceFileLoader("run_flake8",
                                                  os.path.join(TOP, "tools", "run-flake8"))
    spec = importlib.util.spec_from_loader("run_flake8", loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    found = {os.path.relpath(p, TOP) for p in module.python_files()}
    assert {"tools/run-tests", "test/rostest/check_fault_gallery",
            "scripts/raptor_serial_node", "src/raptor_viz/nodes/serial_node.py"} <= found
    assert not any(p.startswith("build" + os.sep) for p in found)
