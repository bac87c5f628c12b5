"""Tables that restate the code, generated into the docs between markers (`make docs`).

A fact lives in one place: the emulator's fault kinds in raptor_viz.sim.emulator
(fault_kinds), display.launch's arguments in their `doc=` strings, the severity levels in
raptor_viz.link.severity, a data file's values and their reasons in the file (its
comments). The docs show them between

    <!-- generated:NAME (make docs; edit around, not inside) -->
    ...
    <!-- generated:NAME:end -->

and only that text is replaced; the prose around it stays. The pictures drawn from a
graph (docs/architecture.dot) are drawn again. test/dev/test_doc_tables.py fails when a
doc's table or picture is not what its source gives, naming `make docs`.

Development tool (not installed): `python3 -m raptor_viz_dev.doc_tables [--check]`.
"""
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ElementTree

from raptor_viz.cli import check_launch_args
from raptor_viz.link import health, severity
from raptor_viz.model import data_files
from raptor_viz.sim import emulator
from raptor_viz_dev import node_interfaces


def begin_marker(name):
    return "<!-- generated:%s (make docs; edit around, not inside) -->" % name


def end_marker(name):
    return "<!-- generated:%s:end -->" % name


def replace_between(text, begin, end, block):
    """text with what lies between the begin and end markers replaced by block (which
    ends with a newline); ValueError when the markers are not there once each, in order."""
    if text.count(begin) != 1 or text.count(end) != 1 or text.index(begin) > text.index(end):
        raise ValueError("no %r ... %r pair" % (begin, end))
    head, rest = text.split(begin, 1)
    inside, tail = rest.split(end, 1)
    indent = inside[inside.rfind("\n") + 1:]     # the end marker's own, as in a launch file
    return "%s%s\n%s%s%s%s" % (head, begin, block, indent if not indent.strip() else "", end,
                              tail)


def cell(text):
    """Markdown table cell: one line, | escaped."""
    return " ".join(text.split()).replace("|", "\\|")


def fault_kinds_table():
    rows = ["| fault | what it does |", "|---|---|"]
    rows += ["| `%s` | %s |" % (syntax, cell(what)) for syntax, what in emulator.fault_kinds()]
    return "\n".join(rows) + "\n"


def launch_arguments(path):
    """(name, default, doc) of a launch file's own arguments, in its order: its top-level
    <arg default=...>; those with value= are the launch's internals, not arguments."""
    root = ElementTree.parse(path).getroot()
    return [(arg.get("name"), arg.get("default"), arg.get("doc") or "")
            for arg in root.findall("arg") if arg.get("default") is not None]


def display_arguments_table():
    path = os.path.join(data_files.package_dir(), "launch", "display.launch")
    rows = ["| argument | default | what |", "|---|---|---|"]
    for name, default, doc in launch_arguments(path):
        shown = "computed (see what)" if default.startswith("$(eval") else (
            "`%s`" % default if default else "empty")
        rows.append("| `%s` | %s | %s |" % (name, shown, cell(doc)))
    return "\n".join(rows) + "\n"


def launch_check(launch_file, path=None):
    """The <param> (and its <arg>) that runs raptor_check_launch on every argument of a
    launch file (the package's, or the file at path) that cli/check_launch_args.py
    checks; ValueError for an argument it neither checks nor leaves to its user
    (UNCHECKED)."""
    path = path or os.path.join(data_files.package_dir(), "launch", launch_file)
    root = ElementTree.parse(path).getroot()
    internal = {arg.get("name") for arg in root.iter("arg") if arg.get("value") is not None}
    pairs, required = [], []
    for arg in root.findall("arg"):
        name = arg.get("name")
        if arg.get("value") is not None or name in check_launch_args.UNCHECKED:
            continue
        if name not in check_launch_args.CHECKS:
            raise ValueError("%s: argument %s has no check (cli/check_launch_args.py CHECKS) "
                             "and no reason to have none (UNCHECKED)" % (launch_file, name))
        source = check_launch_args.CHECKED_AS.get(name)
        pair = "'%s=$(arg %s)'" % (name, source if source in internal else name)
        # one without a default: not in an <arg value=>, which `roslaunch --ros-args`
        # resolves without it
        (pairs if arg.get("default") is not None else required).append(pair)
    lines, line = [], ""
    for pair in pairs:
        if line and len(line) + len(pair) > 72:
            lines.append(line)
            line = ""
        line = (line + " " + pair).strip()
    lines.append(line)
    # The pairs in an argument of their own: roslaunch's notice after a refusal quotes
    # the <param> as written, and so stays short.
    return ('  <arg name="checked" doc="Internal: the arguments raptor_check_launch checks."\n'
            '       value="%s"/>\n'
            '  <param name="raptor_launch_check"\n'
            '         command="$(find raptor_viz)/scripts/raptor_check_launch %s%s'
            ' $(arg checked)"/>\n' % ("\n              ".join(lines), launch_file,
                                      "".join(" " + pair for pair in required)))


def severity_states():
    """{level: [the flags and states at that level, as the views name them]}."""
    states = {level: [] for level in severity.MEANINGS}
    for flag, level in severity.FLAG_LEVELS.items():
        states[level].append("`%s`" % health.FLAG_NAMES[flag])
    for state, level in severity.LINK_LEVELS.items():
        states[level].append("`link %s`" % health.LINK_NAMES[state])
    for state, level in severity.RECORDING_LEVELS.items():
        states[level].append("`%s`" % state)
    return states


def severity_table():
    states = severity_states()
    rows = ["| level | colour | what it means for the operator | flags and states |",
            "|---|---|---|---|"]
    for level, (colour, meaning) in severity.MEANINGS.items():
        rows.append("| %s | %s | %s | %s |" % (severity.LEVEL_NAMES[level], colour,
                                                cell(meaning), ", ".join(states[level])))
    return "\n".join(rows) + "\n"


KEY_LINE = re.compile(r"^(\s*)([A-Za-z_][A-Za-z0-9_]*):\s*(.*?)\s*$")


def data_file_entries(text):
    """(key, value, comment) of each scalar in a data file, in its order: the comment
    lines just above a key are its reason and source (a mapping's own comment, and a
    comment at the end of a line, are not kept)."""
    entries, comment = [], []
    for line in text.splitlines():
        stripped = line.strip()
        if stripped.startswith("#"):
            comment.append(stripped.lstrip("#").strip())
            continue
        match = KEY_LINE.match(line)
        if match and match.group(3) and not match.group(3).startswith("#"):
            value = match.group(3).split(" #", 1)[0].strip()
            entries.append((match.group(2), value, " ".join(comment)))
        comment = []
    return entries


def data_file_table(relative_path):
    with open(os.path.join(data_files.package_dir(), relative_path), encoding="utf-8") as f:
        entries = data_file_entries(f.read())
    rows = ["| key | value | why (the file's comment) |", "|---|---|---|"]
    rows += ["| `%s` | %s | %s |" % (key, value, cell(why)) for key, value, why in entries]
    return "\n".join(rows) + "\n"


#: (doc, name) -> the function that makes its table.
TABLES = {
    ("docs/real_arm.md", "fault_kinds"): fault_kinds_table,
    ("docs/display.md", "display_arguments"): display_arguments_table,
    ("docs/health.md", "severity_levels"): severity_table,
    ("docs/clearance.md", "clearance_thresholds"):
        lambda: data_file_table("config/raptor/clearance.yaml"),
    ("launch/display.launch", "launch_check"): lambda: launch_check("display.launch"),
    ("launch/replay.launch", "launch_check"): lambda: launch_check("replay.launch"),
}


def generated(top=None, tables=None):
    """{doc path: its text with every table made again}, for the docs of TABLES (or of
    the tables given)."""
    top = top or data_files.package_dir()
    texts = {}
    for (doc, name), make in (TABLES if tables is None else tables).items():
        path = os.path.join(top, doc)
        if path not in texts:
            with open(path, encoding="utf-8") as stream:
                texts[path] = stream.read()
        texts[path] = replace_between(texts[path], begin_marker(name), end_marker(name),
                                      make())
    return texts


#: Tables read from a running display (raptor_viz_dev.node_interfaces), made by `make
#: docs` only (about 15 s, a master of its own); check_liveness compares them
#: (test/liveness.test), not the pytests.
LIVE_TABLES = {
    ("docs/architecture.md", "node_interfaces"):
        lambda: node_interfaces.table(node_interfaces.observe()),
}

#: Pictures drawn from a source in the repository: (picture, source, dot's -T format).
#: Graphviz's dot (Debian's graphviz, tools/apt-packages.txt) draws the same bytes from
#: the same file, so a picture can be compared with a fresh drawing.
DRAWN = (("docs/images/architecture.png", "docs/architecture.dot", "png"),)


def drawn(top=None):
    """{picture path: the bytes dot draws from its source now}."""
    top = top or data_files.package_dir()
    return {os.path.join(top, picture): subprocess.run(
        ["dot", "-T" + kind, os.path.join(top, source)], stdout=subprocess.PIPE,
        check=True).stdout for picture, source, kind in DRAWN}


def main(argv):
    """Writes the tables and pictures (or, with --check, names the docs whose tables or
    pictures are stale and exits 1; the live tables are not checked here)."""
    stale = []
    tables = dict(TABLES)
    if "--check" not in argv:
        tables.update(LIVE_TABLES)
    made = {path: text.encode("utf-8") for path, text in generated(tables=tables).items()}
    made.update(drawn())
    for path, data in made.items():
        with open(path, "rb") as stream:
            if stream.read() == data:
                continue
        stale.append(os.path.relpath(path, data_files.package_dir()))
        if "--check" not in argv:
            with open(path + ".tmp", "wb") as stream:
                stream.write(data)
            os.replace(path + ".tmp", path)
    if stale:
        print("%s: %s" % ("stale, run `make docs`" if "--check" in argv else "written",
                          ", ".join(stale)))
    return 1 if stale and "--check" in argv else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
