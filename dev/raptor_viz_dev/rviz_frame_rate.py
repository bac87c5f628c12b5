"""The rostests' rviz: the package's .rviz files with a lower Frame Rate.

rviz on llvmpipe costs about 0.7 cores at the operator's 30 frames/s (docs/performance.md)
whether or not anything is looked at; the render tests photograph poses and warnings
that have held a second, which 10 frames/s draws as well. At a third of the CPU such a
test can run beside another instead of alone (tools/run-tests), so `make test` costs
less. How many frames per second rviz and the console show is measured by `make bench`
(bench/display.py) with the files as they are. Pictures for the docs
(RAPTOR_DOC_PICTURES=1) are taken at the files' own rate: rviz's corner shows it.

Development tool (not installed).
"""
import os
import tempfile

import yaml

#: What the rostests' rviz draws at (frames/s).
TEST_FRAME_RATE = 10


def at_frame_rate(config_path, frame_rate=TEST_FRAME_RATE, folder=None):
    """The path of a copy of config_path with Global Options' Frame Rate frame_rate,
    written to folder (a new temporary one by default: rostests run side by side);
    ValueError if the file has no Frame Rate to change. config_path itself when the
    docs' pictures are being taken."""
    if os.environ.get("RAPTOR_DOC_PICTURES") == "1":
        return config_path
    with open(config_path) as stream:
        config = yaml.safe_load(stream)
    options = config.get("Visualization Manager", {}).get("Global Options", {})
    if "Frame Rate" not in options:
        raise ValueError("%s: no Visualization Manager / Global Options / Frame Rate"
                         % config_path)
    options["Frame Rate"] = frame_rate
    folder = folder or tempfile.mkdtemp(prefix="raptor_rviz_")
    path = os.path.join(folder, os.path.basename(config_path))
    with open(path, "w") as stream:
        stream.write("# %s at %g frames/s (raptor_viz_dev.rviz_frame_rate); do not edit.\n"
                     % (config_path, frame_rate))
        yaml.safe_dump(config, stream, default_flow_style=False)
    return path
