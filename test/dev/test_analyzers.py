"""config/diagnostic_analyzers.yaml is what the liveness table makes, and it groups every
part's statuses, stale when raptor_watch calls the part silent."""
import yaml

from raptor_viz.display import liveness
from raptor_viz_dev import analyzers


def test_the_file_is_generated_from_the_liveness_table():
    assert analyzers.main(["--check"]) == 0


def test_each_status_falls_to_its_own_part_stale_at_the_silence():
    parts = yaml.safe_load(analyzers.text())["analyzers"]["raptor"]["analyzers"]
    assert set(parts) == set(liveness.PARTS)
    for node in liveness.PARTS:
        name = "%s: Some task" % node
        matching = [n for n, a in parts.items() if name.startswith(a["find_and_remove_prefix"])]
        assert matching == [node]
        assert parts[node]["timeout"] == liveness.load().silent_after_s


def test_another_silence_would_make_another_file():
    settings = liveness.load()._replace(silent_after_s=3.0)
    assert analyzers.text(settings) != analyzers.text()
