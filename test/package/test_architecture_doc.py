"""docs/architecture.md and its picture agree with the tree: the layout table names every
folder that exists and no other, the data-flow graph (docs/architecture.dot) has every
script. (The PNG drawn from the graph: test/dev/test_doc_tables.py.)"""
import os
import re

from conftest import PACKAGE_DIR

DOC = os.path.join(PACKAGE_DIR, "docs", "architecture.md")
DOT = os.path.join(PACKAGE_DIR, "docs", "architecture.dot")

#: Top-level folders the layout table leaves out: make's output, not in the repository.
NOT_IN_LAYOUT = {"build"}
DOT_KEYWORDS = {"graph", "node", "edge", "digraph", "subgraph", "strict"}


def read(path):
    with open(path, encoding="utf-8") as stream:
        return stream.read()


def subfolders(path):
    return sorted(name for name in os.listdir(path)
                  if os.path.isdir(os.path.join(path, name))
                  and not name.startswith((".", "__")))


# -- the layout table ------------------------------------------------------------------

def layout_folders(markdown):
    """The folders named (`like/this/`) in the first column of the table whose header
    is | folder | what it holds | what it may import |, without their trailing slash."""
    lines = markdown.splitlines()
    header = [i for i, line in enumerate(lines)
              if re.match(r"^\|\s*folder\s*\|\s*what it holds\s*\|\s*what it may import\s*\|",
                          line)]
    assert len(header) == 1, "docs/architecture.md needs one layout table (folder | what " \
                             "it holds | what it may import), found %d" % len(header)
    folders = []
    for line in lines[header[0] + 2:]:
        if not line.startswith("|"):
            break
        first_cell = line.split("|")[1]
        folders += [name.rstrip("/") for name in re.findall(r"`([^`]+/)`", first_cell)]
    return folders


def missing_from_layout(package_dir, folders):
    """Folders of src/raptor_viz/ and top-level folders that the table does not name.
    A top-level folder counts as named if the table names it or a folder in it."""
    named = set(folders)
    missing = ["src/raptor_viz/" + name
               for name in subfolders(os.path.join(package_dir, "src", "raptor_viz"))
               if "src/raptor_viz/" + name not in named]
    missing += [name for name in subfolders(package_dir)
                if name not in NOT_IN_LAYOUT
                and not any(f == name or f.startswith(name + "/") for f in named)]
    return missing


def test_the_layout_table_names_every_folder_of_the_package():
    missing = missing_from_layout(PACKAGE_DIR, layout_folders(read(DOC)))
    assert not missing, "docs/architecture.md: the layout table lacks %s" % ", ".join(missing)


def test_every_folder_the_layout_table_names_exists():
    folders = layout_folders(read(DOC))
    absent = [f for f in folders if not os.path.isdir(os.path.join(PACKAGE_DIR, f))]
    assert folders and not absent, "docs/architecture.md names folders that do not " \
                                   "exist: %s" % ", ".join(absent)


# -- the graph -------------------------------------------------------------------------

def dot_graph(text):
    """(node ids, edges) of docs/architecture.dot, written one statement per line with
    unquoted ids (the file says so)."""
    text = "\n".join(line for line in text.splitlines() if not line.lstrip().startswith("//"))
    edges = set(re.findall(r"^\s*(\w+)\s*->\s*(\w+)", text, re.M))
    nodes = {name for name in re.findall(r"^\s*(\w+)\s*(?:\[|;|$)", text, re.M)
             if name not in DOT_KEYWORDS}
    nodes |= {name for edge in edges for name in edge}
    return nodes, edges


def test_every_script_is_a_node_of_the_graph():
    nodes, _ = dot_graph(read(DOT))
    scripts = sorted(name for name in os.listdir(os.path.join(PACKAGE_DIR, "scripts"))
                     if not name.startswith("."))
    missing = [name for name in scripts if name not in nodes]
    assert scripts and not missing, "docs/architecture.dot lacks the scripts %s" \
                                    % ", ".join(missing)


def test_the_page_shows_the_picture():
    assert "](images/architecture.png)" in read(DOC)


# -- the README's table ------------------------------------------------------------------

def readme_paths(markdown):
    """The paths (`like/this/` or `like/this.file`) in the first column of the README's
    table under "What is in the package"."""
    section = markdown.split("## What is in the package", 1)[1].split("\n## ", 1)[0]
    paths = []
    for line in section.splitlines():
        if line.startswith("|") and not line.startswith("|---") and "| path |" not in line:
            paths += re.findall(r"`([^`]+)`", line.split("|")[1])
    return paths


def test_the_readme_table_matches_the_tree():
    paths = readme_paths(read(os.path.join(PACKAGE_DIR, "README.md")))
    absent = [p for p in paths if not os.path.exists(os.path.join(PACKAGE_DIR, p))]
    assert paths and not absent, "README.md names paths that do not exist: %s" % absent
    folders = [p.rstrip("/") for p in paths if p.endswith("/")]
    missing = missing_from_layout(PACKAGE_DIR, folders)
    assert not missing, "README.md's table lacks %s" % ", ".join(missing)
