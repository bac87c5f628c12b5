"""The node interfaces table (docs/architecture.md) from the master's system state: only
our nodes, without what every rospy node has. That the table is the running display's is
check_liveness's test (test/liveness.test)."""
from raptor_viz_dev import node_interfaces

STATE = (
    [["/raptor", ["/raptor_serial_node"]], ["/rosout", ["/raptor_serial_node", "/rviz"]],
     ["/diagnostics", ["/raptor_serial_node", "/raptor_watch"]], ["/tf", ["/rviz"]]],
    [["/raptor/latest", ["/raptor_watch", "/rviz"]], ["/diagnostics", ["/raptor_watch"]]],
    [["/raptor/acknowledge", ["/raptor_serial_node"]],
     ["/raptor_serial_node/get_loggers", ["/raptor_serial_node"]],
     ["/raptor_watch/set_logger_level", ["/raptor_watch"]]],
)


def test_each_node_gets_its_own_topics_and_services_only():
    found = node_interfaces.interfaces(STATE, ["raptor_serial_node", "raptor_watch"])
    assert found == {
        "raptor_serial_node": (("/diagnostics", "/raptor"), (), ("/raptor/acknowledge",)),
        "raptor_watch": (("/diagnostics",), ("/diagnostics", "/raptor/latest"), ()),
    }


def test_a_changed_graph_is_a_changed_table():
    nodes = ["raptor_serial_node", "raptor_watch"]
    before = node_interfaces.table(node_interfaces.interfaces(STATE, nodes))
    publishers = STATE[0] + [["/raptor/health", ["/raptor_serial_node"]]]
    after = node_interfaces.table(node_interfaces.interfaces((publishers,) + STATE[1:], nodes))
    assert before != after and "`/raptor/health`" in after
    assert "| `raptor_watch` | `/diagnostics` | `/diagnostics`<br>`/raptor/latest` | - |" \
        in before
