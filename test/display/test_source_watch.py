"""display/source_watch.py: /raptor is taken only while two nodes publish it."""
from raptor_viz.display import source_watch


class Master(object):
    def __init__(self):
        self.nodes = ["/raptor_serial_node"]
        self.answers = True
        self.subscribed = []
        self.unsubscribed = []

    def publishers(self, topic):
        if not self.answers:
            raise OSError("connection refused")
        assert topic == "/raptor"
        return list(self.nodes)

    def subscribe(self, topic):
        self.subscribed.append(topic)
        return "handle %d" % len(self.subscribed)

    def unsubscribe(self, handle):
        self.unsubscribed.append(handle)


def watch(master):
    return source_watch.SourceWatch("/raptor", master.publishers, master.subscribe,
                                    master.unsubscribe)


def test_one_publisher_is_not_subscribed_to():
    master = Master()
    sentinel = watch(master)
    for _ in range(3):
        sentinel.check()
    assert master.subscribed == [] and not sentinel.watching


def test_a_second_publisher_is_subscribed_to_once_and_let_go_when_it_leaves():
    master = Master()
    sentinel = watch(master)
    sentinel.check()
    master.nodes.append("/impostor")
    sentinel.check()
    sentinel.check()
    assert master.subscribed == ["/raptor"] and sentinel.watching
    assert sentinel.publishing == ["/impostor", "/raptor_serial_node"]
    master.nodes.remove("/impostor")
    sentinel.check()
    assert master.unsubscribed == ["handle 1"] and not sentinel.watching
    master.nodes.append("/impostor")
    sentinel.check()
    assert master.subscribed == ["/raptor", "/raptor"]


def test_a_master_that_does_not_answer_changes_nothing():
    master = Master()
    sentinel = watch(master)
    master.nodes.append("/impostor")
    sentinel.check()
    master.answers = False
    sentinel.check()
    assert sentinel.watching and master.unsubscribed == []
