"""The package is a clean catkin package: catkin_lint finds nothing, executables and
every Python subpackage install, and catkin_make run_tests runs the pytests too."""
import ast
import os
import re
import subprocess

from conftest import PACKAGE_DIR


def package_path():
    return subprocess.run(["rospack", "find", "raptor_viz"], stdout=subprocess.PIPE,
                          check=True).stdout.decode().strip()


def test_catkin_lint_reports_nothing():
    # --offline: the rosdep database needs the network, so rosdep keys are not resolved.
    result = subprocess.run(["catkin_lint", "--strict", "-W2", "--offline", package_path()],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, check=False)
    output = result.stdout.decode()
    assert result.returncode == 0, output
    assert "found 0 problems" in output, output


def test_every_script_is_installed_and_every_subpackage_is_listed():
    cmake = open(os.path.join(PACKAGE_DIR, "CMakeLists.txt")).read()
    installed = re.search(r"catkin_install_python\(PROGRAMS(.*?)DESTINATION", cmake, re.S)
    scripts = sorted("scripts/" + n for n in os.listdir(os.path.join(PACKAGE_DIR, "scripts")))
    assert sorted(installed.group(1).split()) == scripts
    # setup.py: the devel space finds any subpackage, an install only the listed ones
    setup = ast.parse(open(os.path.join(PACKAGE_DIR, "setup.py")).read())
    listed = next(ast.literal_eval(k.value) for n in ast.walk(setup) if isinstance(n, ast.Call)
                  for k in n.keywords if k.arg == "packages")
    src = os.path.join(PACKAGE_DIR, "src")
    found = sorted(os.path.relpath(root, src).replace(os.sep, ".")
                   for root, _, files in os.walk(src) if "__init__.py" in files)
    assert sorted(listed) == found


def test_catkin_make_run_tests_runs_the_pytests():
    cmake = open(os.path.join(PACKAGE_DIR, "CMakeLists.txt")).read()
    assert "catkin_run_tests_target(pytest unit" in cmake
    assert "tools/run-pytest" in cmake


def test_a_workspace_that_holds_the_checkout_finds_each_launch_file_once(tmp_path):
    """The README's Noetic route puts this checkout in ~/catkin_ws/src/raptor_viz. After
    `make` has built its private workspace inside the checkout, roslaunch must still find
    one display.launch (it walks the package's folders, all but hidden ones)."""
    assert os.path.isdir(os.path.join(PACKAGE_DIR, "build")), "run make first"
    src = tmp_path / "src"
    src.mkdir()
    os.symlink(os.path.realpath(PACKAGE_DIR), str(src / "raptor_viz"))

    def without_our_workspace(name, first=()):
        kept = [p for p in os.environ.get(name, "").split(os.pathsep)
                if p and "raptor_viz" not in p and "/.ws/" not in p + "/"]
        return os.pathsep.join(list(first) + kept)
    # as the user's own workspace sees it: make's private one is not sourced there
    env = dict(os.environ, ROS_PACKAGE_PATH=without_our_workspace("ROS_PACKAGE_PATH", [str(src)]),
               CMAKE_PREFIX_PATH=without_our_workspace("CMAKE_PREFIX_PATH"))
    found = subprocess.run(["rospack", "find", "raptor_viz"], env=env, stdout=subprocess.PIPE,
                           check=True).stdout.decode().strip()
    assert found == str(src / "raptor_viz")
    result = subprocess.run(["roslaunch", "--nodes", "raptor_viz", "display.launch"], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, check=False)
    assert result.returncode == 0, result.stdout.decode()
    assert "/raptor_serial_node" in result.stdout.decode()
    assert os.path.isfile(os.path.join(PACKAGE_DIR, "build", "CATKIN_IGNORE"))
    # catkin_make builds what catkin_pkg's crawl finds in src/: one package, once (the
    # crawl follows links and would also find build/.ws/src/raptor_viz without the marker)
    from catkin_pkg.packages import find_packages
    found = find_packages(str(src))
    assert [package.name for package in found.values()] == ["raptor_viz"], found
    inner = find_packages(os.path.join(PACKAGE_DIR, "build"))
    assert inner == {}, "build/ holds a package catkin would find: %s" % sorted(inner)
