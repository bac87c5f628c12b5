"""raptor_health_markers: the health report (raptor/health) drawn into the 3D view.

Publishes raptor/health_markers (visualization_msgs/MarkerArray): each link whose pose
cannot be trusted is drawn again in its severity's colour (raptor_viz.link.severity: red
for ERROR, amber for WARN), with a short text saying why. The markers are frame-locked
to the links, so they move with the arm.
"""
import rospy
from geometry_msgs.msg import Point, Pose, Quaternion, Vector3
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

from raptor_viz.display import health_markers
from raptor_viz.model import transforms, urdf_model
from raptor_viz.msg import ArmHealth

TEXT_HEIGHT = 0.07   # m
TEXT_LIFT = 0.12     # m above the link's origin


class HealthMarkers(object):
    """urdf: model.urdf_model.UrdfModel of robot_description; publisher: takes a
    MarkerArray (raptor/health_markers, latched)."""

    def __init__(self, urdf, publisher):
        self.urdf = urdf
        self.publisher = publisher
        self.shown = None

    def on_health(self, report):
        highlights = health_markers.highlights(report, self.urdf)
        if highlights == self.shown:
            return
        self.shown = highlights
        markers = [Marker(action=Marker.DELETEALL)]
        for index, highlight in enumerate(highlights):
            markers += self.markers_for(index, highlight)
        self.publisher.publish(MarkerArray(markers=markers))

    def markers_for(self, index, highlight):
        color = ColorRGBA(*highlight.color)
        result = []
        visual = health_markers.link_visual(self.urdf, highlight.link)
        if visual is not None:
            mesh = Marker(type=Marker.MESH_RESOURCE, ns="raptor_health", id=2 * index,
                          mesh_resource=visual.filename, frame_locked=True, color=color,
                          pose=Pose(position=Point(*visual.xyz), orientation=Quaternion(*transforms.quaternion_from_rpy(visual.rpy))),
                          scale=Vector3(*visual.scale))
            mesh.header.frame_id = highlight.link
            result.append(mesh)
        if highlight.text:
            text = Marker(type=Marker.TEXT_VIEW_FACING, ns="raptor_health_text", id=2 * index + 1,
                          text=highlight.text, frame_locked=True, color=ColorRGBA(1, 1, 1, 1),
                          pose=Pose(position=Point(0, 0, TEXT_LIFT),
                                    orientation=Quaternion(0, 0, 0, 1)),
                          scale=Vector3(0, 0, TEXT_HEIGHT))
            text.header.frame_id = highlight.link
            result.append(text)
        return result


def main():
    rospy.init_node("raptor_health_markers")
    node = HealthMarkers(urdf_model.UrdfModel(rospy.get_param("robot_description")),
                         rospy.Publisher("raptor/health_markers", MarkerArray, queue_size=2,
                                         latch=True))
    rospy.Subscriber("raptor/health", ArmHealth, node.on_health, queue_size=10)
    rospy.spin()


if __name__ == "__main__":
    main()
