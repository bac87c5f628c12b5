"""config/diagnostic_analyzers.yaml, made from the liveness table: diagnostic_aggregator's
view of raptor_viz, for rqt_robot_monitor users (Noetic; neither is in Debian 12).

One GenericAnalyzer per part of display.liveness.PARTS, under "Raptor", matching the
part's statuses ("raptor_clearance: Clearance" ...) with the node's name removed, and
stale after liveness.yaml's silent_after_s: rqt_robot_monitor greys a part at the moment
raptor_watch and the console name it silent. The file is generated, never edited:

  python3 -m raptor_viz_dev.analyzers          writes it
  python3 -m raptor_viz_dev.analyzers --check  exit 1 if it is not what this makes
"""
import os
import sys

import yaml

from raptor_viz.display import liveness
from raptor_viz.model import data_files

PATH = os.path.join("config", "diagnostic_analyzers.yaml")
HEADER = """\
# diagnostic_aggregator's view of raptor_viz (docs/reliability.md). GENERATED from
# src/raptor_viz/display/liveness.py (PARTS) and config/raptor/liveness.yaml
# (silent_after_s) by `python3 -m raptor_viz_dev.analyzers`: do not edit.
# Load it as the aggregator's parameters, e.g. on Noetic:
#   rosparam load $(rospack find raptor_viz)/config/diagnostic_analyzers.yaml /diagnostic_aggregator
#   rosrun diagnostic_aggregator aggregator_node
"""


def analyzers(settings=None):
    """The aggregator's parameters, as a dict."""
    settings = liveness.load() if settings is None else settings
    parts = {}
    for node in liveness.PARTS:
        parts[node] = {
            "type": "diagnostic_aggregator/GenericAnalyzer",
            "path": node,
            "find_and_remove_prefix": "%s: " % node,
            "timeout": float(settings.silent_after_s),
        }
    return {"analyzers": {"raptor": {
        "type": "diagnostic_aggregator/AnalyzerGroup",
        "path": "Raptor",
        "analyzers": parts,
    }}}


def text(settings=None):
    return HEADER + yaml.safe_dump(analyzers(settings), sort_keys=False, width=100)


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    path = os.path.join(data_files.package_dir(), PATH)
    wanted = text()
    if "--check" in argv:
        try:
            with open(path, encoding="utf-8") as stream:
                current = stream.read()
        except OSError:
            current = None
        if current != wanted:
            sys.stderr.write("%s is not what raptor_viz_dev.analyzers makes: run "
                             "python3 -m raptor_viz_dev.analyzers\n" % PATH)
            return 1
        return 0
    with open(path, "w", encoding="utf-8") as stream:
        stream.write(wanted)
    print("wrote %s" % PATH)
    return 0


if __name__ == "__main__":
    sys.exit(main())
