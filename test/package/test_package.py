"""The package is a clean catkin package: catkin_lint finds nothing, executables install."""
import subprocess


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
