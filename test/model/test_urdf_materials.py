"""A link visual's colour as the URDF gives it (model/urdf_model.py: visual_rgba), and a
URDF parameter that is no URDF refused in one line naming it (read)."""
import pytest

from raptor_viz.model import urdf_model

DOCUMENT = """<robot name="r">
  <material name="orange"><color rgba="1 0.5 0 1"/></material>
  <material name="plain"/>
  <link name="base"><visual><geometry><box size="1 1 1"/></geometry>
    <material name="orange"/></visual></link>
  <link name="inline"><visual><geometry><box size="1 1 1"/></geometry>
    <material name="orange"><color rgba="0 0 1 0.5"/></material></visual></link>
  <link name="bad_inline"><visual><geometry><box size="1 1 1"/></geometry>
    <material name="orange"><color rgba="0 0 1"/></material></visual></link>
  <link name="unnamed"><visual><geometry><box size="1 1 1"/></geometry>
    <material name="nowhere"/></visual></link>
  <link name="colourless"><visual><geometry><box size="1 1 1"/></geometry>
    <material name="plain"/></visual></link>
  <link name="bare"><visual><geometry><box size="1 1 1"/></geometry></visual></link>
  <link name="invisible"/>
  %s
</robot>"""
JOINTS = "".join('<joint name="j_%s" type="fixed"><parent link="base"/><child link="%s"/>'
                 '</joint>' % (link, link) for link in ("inline", "bad_inline", "unnamed",
                                                        "colourless", "bare", "invisible"))
URDF = urdf_model.UrdfModel(DOCUMENT % JOINTS)


def test_a_named_material_gives_its_colour():
    assert URDF.visual_rgba("base") == (1.0, 0.5, 0.0, 1.0)
    assert URDF.materials["orange"] == (1.0, 0.5, 0.0, 1.0)


def test_a_visuals_own_colour_comes_before_the_named_one():
    assert URDF.visual_rgba("inline") == (0.0, 0.0, 1.0, 0.5)


def test_a_bad_own_colour_is_no_colour_not_the_named_one():
    """The visual said what it meant, wrongly: not silently another colour."""
    assert URDF.visual_rgba("bad_inline") is None


@pytest.mark.parametrize("link", ["unnamed", "colourless", "bare", "invisible"])
def test_no_colour_without_one_given(link):
    assert URDF.visual_rgba(link) is None


@pytest.mark.parametrize("text", ["<robot", "not xml at all",
                                  '<robot name="r"><link name="a"/><link name="b"/></robot>'])
def test_a_parameter_that_is_no_urdf_is_refused_naming_it(text):
    with pytest.raises(ValueError, match=r"^robot_description_x: not a URDF: "):
        urdf_model.read(text, "robot_description_x")


def test_a_urdf_is_read():
    assert urdf_model.read(DOCUMENT % JOINTS, "p").root == "base"
