"""A second publisher of the arm's joint states, watched without taking every frame.

On a live source the tf publisher reads raptor/latest, which only raptor_serial_node
publishes, so a second node publishing /raptor (a sim or a replay left running, a
rostopic pub: issue 20) would never reach it and never be named. Subscribing to /raptor
to find out would cost the serial node a hand-off and a send per frame, and this node a
read per frame, for a fault that is rare (issue 21). So the master is asked every few
tenths of a second who publishes the topic; only while more than one node does is the
topic taken (raw, undecoded), so that display.one_source sees who actually sends and
says "two sources" as it does for a topic it reads. No ROS here: the master query and the
subscription are given.
"""


class SourceWatch(object):
    """topic: the joint states' topic to watch (resolved); publishers(topic) -> the nodes
    that publish it now (raises on a master that does not answer); subscribe(topic) ->
    a handle; unsubscribe(handle)."""

    def __init__(self, topic, publishers, subscribe, unsubscribe):
        self.topic = topic
        self.publishers = publishers
        self.subscribe = subscribe
        self.unsubscribe = unsubscribe
        self.handle = None
        self.publishing = []

    @property
    def watching(self):
        return self.handle is not None

    def check(self):
        """Once per period: subscribed while two or more nodes publish the topic, not
        subscribed otherwise. A master that does not answer changes nothing (the
        master watch says so)."""
        try:
            self.publishing = sorted(self.publishers(self.topic))
        except Exception:   # the master is gone or slow: keep what we have
            return
        if len(self.publishing) > 1 and self.handle is None:
            self.handle = self.subscribe(self.topic)
        elif len(self.publishing) <= 1 and self.handle is not None:
            handle, self.handle = self.handle, None
            self.unsubscribe(handle)
