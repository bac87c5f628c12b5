<?xml version="1.0"?>
<!--
  Kraft Raptor FFM: the arm as one macro, its numbers read from config/raptor/*.yaml
  (kinematics.yaml: thesis Table 4.1; joint_limits.yaml: Table 4.2; collision.yaml).

  Frames (REP-103): every link frame sits on its joint's axis and, at the zero pose, is
  parallel to base_link (x forward, y left, z up). At the zero pose the upper arm stands
  vertical, the forearm is folded down in front of it and the gripper points down.
  The D-H frames of src/raptor_viz/model/kinematics.py share these origins and joint axes:
  D-H z0..z5 are the axes of shoulder_azimuth..wrist_rotate; D-H frame 6 is tool0.

  Meshes are in the CAD assembly frame (x forward, y up, z lateral; millimetres), like the
  manufacturer's export: each visual is placed with the CAD-to-URDF mapping of
  kinematics.yaml and shifted by its link's position. mesh_dir may point to the
  manufacturer's STL files instead of the generated ones (same names); mesh_rpy turns
  them if their axes are not the CAD frame's (docs/kinematics.md, "Manufacturer meshes").

  The three data files are checked first (raptor_data_checks.xacro): a bad one stops
  xacro with one line naming the file and the key.
-->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:include filename="raptor_data_checks.xacro"/>

  <!-- A CAD-frame point (mm) as a URDF-frame vector (m): p_urdf = to_urdf * p * unit_m. -->
  <xacro:macro name="raptor_cad_to_urdf_xyz" params="p">
    <xacro:property name="m" value="${cad['to_urdf']}"/>
    <xacro:property name="u" value="${cad['unit_m']}"/>
    <xacro:property name="raptor_xyz" scope="parent" value="${[
        (m[0][0] * p[0] + m[0][1] * p[1] + m[0][2] * p[2]) * u,
        (m[1][0] * p[0] + m[1][1] * p[1] + m[1][2] * p[2]) * u,
        (m[2][0] * p[0] + m[2][1] * p[1] + m[2][2] * p[2]) * u]}"/>
  </xacro:macro>

  <!-- Visual mesh of a link whose frame is at CAD position g (mm). The offset puts the
       mesh's assembly origin on base_link's, whatever its axes (mesh_rpy); the meshes
       share one origin, as parts exported from one CAD assembly do. -->
  <xacro:macro name="raptor_visual" params="file g color">
    <xacro:raptor_cad_to_urdf_xyz p="${g}"/>
    <visual>
      <origin xyz="${-raptor_xyz[0]} ${-raptor_xyz[1]} ${-raptor_xyz[2]}" rpy="${raptor_mesh_rpy}"/>
      <geometry>
        <mesh filename="${mesh_dir}/${file}" scale="${cad['unit_m']} ${cad['unit_m']} ${cad['unit_m']}"/>
      </geometry>
      <material name="${color}"/>
    </visual>
  </xacro:macro>

  <!-- Collision: one cylinder from p0 to p1 (CAD mm, zero pose) in a link at CAD g (mm). -->
  <xacro:macro name="raptor_collision" params="shape g">
    <xacro:raptor_cad_to_urdf_xyz p="${[shape['p0_mm'][0] - g[0], shape['p0_mm'][1] - g[1], shape['p0_mm'][2] - g[2]]}"/>
    <xacro:property name="c0" value="${raptor_xyz}" lazy_eval="false"/>
    <xacro:raptor_cad_to_urdf_xyz p="${[shape['p1_mm'][0] - g[0], shape['p1_mm'][1] - g[1], shape['p1_mm'][2] - g[2]]}"/>
    <xacro:property name="c1" value="${raptor_xyz}" lazy_eval="false"/>
    <xacro:property name="axis" value="${[c1[0] - c0[0], c1[1] - c0[1], c1[2] - c0[2]]}"/>
    <xacro:property name="length" value="${sqrt(axis[0]**2 + axis[1]**2 + axis[2]**2)}"/>
    <collision>
      <!-- A cylinder's axis is its z: pitch it by the axis's polar angle, yaw by its azimuth. -->
      <origin xyz="${(c0[0] + c1[0]) / 2} ${(c0[1] + c1[1]) / 2} ${(c0[2] + c1[2]) / 2}"
              rpy="0 ${acos(axis[2] / length)} ${atan2(axis[1], axis[0])}"/>
      <geometry>
        <cylinder radius="${shape['radius_mm'] * cad['unit_m']}" length="${length}"/>
      </geometry>
    </collision>
  </xacro:macro>

  <!-- A revolute joint with its limits from joint_limits.yaml (joint_limits_interface's
       schema, radians); without position limits (has_position_limits: false) it is a
       continuous joint, which has only velocity and effort limits. -->
  <xacro:macro name="raptor_revolute" params="prefix name parent child offset axis">
    <xacro:property name="lim" value="${limits[name]}"/>
    <xacro:raptor_cad_to_urdf_xyz p="${offset}"/>
    <joint name="${prefix}${name}" type="${'revolute' if lim['has_position_limits'] else 'continuous'}">
      <parent link="${prefix}${parent}"/>
      <child link="${prefix}${child}"/>
      <origin xyz="${raptor_xyz[0]} ${raptor_xyz[1]} ${raptor_xyz[2]}" rpy="0 0 0"/>
      <axis xyz="${axis}"/>
      <xacro:if value="${lim['has_position_limits']}">
        <limit lower="${lim['min_position']}" upper="${lim['max_position']}"
               velocity="${lim['max_velocity']}" effort="${lim['max_effort']}"/>
      </xacro:if>
      <xacro:unless value="${lim['has_position_limits']}">
        <limit velocity="${lim['max_velocity']}" effort="${lim['max_effort']}"/>
      </xacro:unless>
    </joint>
  </xacro:macro>

  <!-- A link with its mesh and collision cylinder; g is its frame's CAD position (mm). -->
  <xacro:macro name="raptor_link" params="prefix name file g color">
    <link name="${prefix}${name}">
      <xacro:raptor_visual file="${file}" g="${g}" color="${color}"/>
      <xacro:raptor_collision shape="${collision_shapes[name]}" g="${g}"/>
    </link>
  </xacro:macro>

  <!--
    The arm. parent: the link it is mounted on (an ROV frame), or "" to make base_link
    the root; origin: base_link's pose in parent. The *_file params are the YAML files.
    mesh_rpy: the visual meshes' orientation in their link, "roll pitch yaw" in radians;
    empty: the rotation of kinematics.yaml's cad_frame.to_urdf (a +90 deg roll), right
    for meshes in the CAD frame such as the generated ones. palette: the materials'
    colours, "neutral" (default: greys, the measured arm's normal look), "real" (the
    Raptor's own steel and orange; "arm" is the same, its older name) or "preview" (the
    preview arm's, docs/reach.md).
  -->
  <xacro:macro name="raptor_arm"
               params="prefix:='' parent:='' *origin kinematics_file limits_file collision_file
                       mesh_dir:='package://raptor_viz/meshes/visual' mesh_rpy:='' palette:='neutral'">
    <xacro:property name="geometry" value="${xacro.load_yaml(kinematics_file)}"/>
    <xacro:property name="limits_document" value="${xacro.load_yaml(limits_file)}"/>
    <xacro:property name="collision_document" value="${xacro.load_yaml(collision_file)}"/>
    <xacro:raptor_data_label path="${kinematics_file}"/>
    <xacro:raptor_check_kinematics file="${raptor_label}" document="${geometry}"/>
    <xacro:raptor_data_label path="${limits_file}"/>
    <xacro:raptor_check_joint_limits file="${raptor_label}" document="${limits_document}"/>
    <xacro:raptor_data_label path="${collision_file}"/>
    <xacro:raptor_check_collision file="${raptor_label}" document="${collision_document}"/>
    <xacro:raptor_check_mesh_rpy text="${mesh_rpy}"/>

    <xacro:property name="cad" value="${geometry['cad_frame']}"/>
    <xacro:property name="off" value="${geometry['joint_offsets_mm']}"/>
    <xacro:property name="limits" value="${limits_document['joint_limits']}"/>
    <xacro:property name="collision_shapes" value="${collision_document['collision']}"/>
    <xacro:property name="tool_mm" value="${geometry['tool_length_mm']}"/>
    <!-- The visuals' rpy: mesh_rpy's numbers, or cad_frame.to_urdf's rotation as rpy. -->
    <xacro:property name="to_urdf" value="${cad['to_urdf']}"/>
    <xacro:property name="raptor_mesh_rpy" lazy_eval="false" value="${
        ' '.join(str(float(v)) for v in str(mesh_rpy).split()) if str(mesh_rpy).strip() else
        '%s %s %s' % (atan2(to_urdf[2][1], to_urdf[2][2]), asin(-to_urdf[2][0]),
                      atan2(to_urdf[1][0], to_urdf[0][0]))}"/>

    <!-- Each link frame's CAD position (mm): the running sum of Table 4.1's joint offsets. -->
    <xacro:property name="g_azimuth" value="${off['shoulder_azimuth']}"/>
    <xacro:property name="g_upper_arm" value="${[g_azimuth[0] + off['shoulder_elevation'][0], g_azimuth[1] + off['shoulder_elevation'][1], g_azimuth[2] + off['shoulder_elevation'][2]]}"/>
    <xacro:property name="g_forearm" value="${[g_upper_arm[0] + off['elbow_pivot'][0], g_upper_arm[1] + off['elbow_pivot'][1], g_upper_arm[2] + off['elbow_pivot'][2]]}"/>
    <xacro:property name="g_wrist_pitch" value="${[g_forearm[0] + off['wrist_pitch'][0], g_forearm[1] + off['wrist_pitch'][1], g_forearm[2] + off['wrist_pitch'][2]]}"/>
    <xacro:property name="g_wrist_yaw" value="${[g_wrist_pitch[0] + off['wrist_yaw'][0], g_wrist_pitch[1] + off['wrist_yaw'][1], g_wrist_pitch[2] + off['wrist_yaw'][2]]}"/>
    <xacro:property name="g_gripper" value="${[g_wrist_yaw[0] + off['wrist_rotate'][0], g_wrist_yaw[1] + off['wrist_rotate'][1], g_wrist_yaw[2] + off['wrist_rotate'][2]]}"/>

    <!-- The materials of the palette. The three names are the links' roles (raptor_steel:
         the wrist and jaws, raptor_dark: the base and gripper, raptor_orange: the turret,
         upper arm and forearm), whatever colour a palette gives them.
         "neutral" (default): greys only. The measured arm is what the operator watches
         all dive long; ISA-101 and EEMUA 201 keep colour for the abnormal, so the
         normal arm carries none and a warning (src/raptor_viz/link/severity.py, red and
         amber, drawn over the flagged link) is the only colour on it. Their lightness
         is chosen against the warning colours, for normal vision, deuteranopia and
         protanopia (dev/raptor_viz_dev/colour_vision.py; figures and target in
         docs/health.md, "Colours and colour vision"): the two light greys lie between
         the red's and the amber's luminance, the dark grey below the red's, each at
         least 1.5:1 from both.
         "real": the Raptor's own steel, dark and orange (as the thesis drew it), for
         whoever wants the picture to look like the arm in the water.
         "preview" (urdf/raptor_preview.urdf.xacro): cyan and blues, nothing of the
         arm's greys or orange, so that the preview arm cannot be taken for the measured
         one, even drawn opaque; rviz's RobotModel Alpha makes it translucent. -->
    <xacro:unless value="${palette in ('neutral', 'real', 'arm', 'preview')}">${xacro.fatal('raptor_arm: palette must be neutral, real or preview, not %r' % palette)}</xacro:unless>
    <xacro:if value="${palette == 'neutral'}">
      <material name="raptor_steel"><color rgba="0.64 0.64 0.64 1.0"/></material>
      <material name="raptor_dark"><color rgba="0.10 0.10 0.10 1.0"/></material>
      <material name="raptor_orange"><color rgba="0.58 0.58 0.58 1.0"/></material>
    </xacro:if>
    <xacro:if value="${palette in ('real', 'arm')}">
      <material name="raptor_steel"><color rgba="0.62 0.64 0.66 1.0"/></material>
      <material name="raptor_dark"><color rgba="0.25 0.26 0.28 1.0"/></material>
      <material name="raptor_orange"><color rgba="0.93 0.45 0.10 1.0"/></material>
    </xacro:if>
    <xacro:if value="${palette == 'preview'}">
      <material name="raptor_steel"><color rgba="0.55 0.90 1.00 1.0"/></material>
      <material name="raptor_dark"><color rgba="0.10 0.40 0.75 1.0"/></material>
      <material name="raptor_orange"><color rgba="0.15 0.75 0.95 1.0"/></material>
    </xacro:if>

    <xacro:if value="${parent != ''}">
      <joint name="${prefix}mount" type="fixed">
        <parent link="${parent}"/>
        <child link="${prefix}base_link"/>
        <xacro:insert_block name="origin"/>
      </joint>
    </xacro:if>

    <xacro:raptor_link prefix="${prefix}" name="base_link" file="base.stl" g="${[0.0, 0.0, 0.0]}" color="raptor_dark"/>
    <!-- Table 4.1 Link-1, the thesis's mesh link-2: turns about the vertical (D-H z0). -->
    <xacro:raptor_link prefix="${prefix}" name="azimuth" file="link-2.stl" g="${g_azimuth}" color="raptor_orange"/>
    <xacro:raptor_link prefix="${prefix}" name="upper_arm" file="link-3.stl" g="${g_upper_arm}" color="raptor_orange"/>
    <xacro:raptor_link prefix="${prefix}" name="forearm" file="link-8.stl" g="${g_forearm}" color="raptor_orange"/>
    <xacro:raptor_link prefix="${prefix}" name="wrist_pitch" file="link-9.stl" g="${g_wrist_pitch}" color="raptor_steel"/>
    <xacro:raptor_link prefix="${prefix}" name="wrist_yaw" file="link-10.stl" g="${g_wrist_yaw}" color="raptor_steel"/>
    <xacro:raptor_link prefix="${prefix}" name="gripper" file="link-11-12.stl" g="${g_gripper}" color="raptor_dark"/>
    <!-- The jaw links sit on the gripper's frame; their meshes are drawn closed. -->
    <xacro:raptor_link prefix="${prefix}" name="jaw_left" file="jaw-11.stl" g="${g_gripper}" color="raptor_steel"/>
    <xacro:raptor_link prefix="${prefix}" name="jaw_right" file="jaw-12.stl" g="${g_gripper}" color="raptor_steel"/>

    <!-- Axes: positive elevation, elbow and pitch turn about -y, so that negative elevation
         tilts the arm forward and positive elbow unfolds it (thesis 6.2, 6.3). -->
    <xacro:raptor_revolute prefix="${prefix}" name="shoulder_azimuth" parent="base_link" child="azimuth"
                           offset="${off['shoulder_azimuth']}" axis="0 0 1"/>
    <xacro:raptor_revolute prefix="${prefix}" name="shoulder_elevation" parent="azimuth" child="upper_arm"
                           offset="${off['shoulder_elevation']}" axis="0 -1 0"/>
    <xacro:raptor_revolute prefix="${prefix}" name="elbow_pivot" parent="upper_arm" child="forearm"
                           offset="${off['elbow_pivot']}" axis="0 -1 0"/>
    <xacro:raptor_revolute prefix="${prefix}" name="wrist_pitch" parent="forearm" child="wrist_pitch"
                           offset="${off['wrist_pitch']}" axis="0 -1 0"/>
    <!-- Wrist yaw: perpendicular to pitch and to the wrist (D-H alpha4 = 90 deg makes it -x). -->
    <xacro:raptor_revolute prefix="${prefix}" name="wrist_yaw" parent="wrist_pitch" child="wrist_yaw"
                           offset="${off['wrist_yaw']}" axis="-1 0 0"/>
    <!-- Wrist rotate: along the gripper, pointing out of the jaws (D-H alpha5 = -90 deg). -->
    <xacro:raptor_revolute prefix="${prefix}" name="wrist_rotate" parent="wrist_yaw" child="gripper"
                           offset="${off['wrist_rotate']}" axis="0 0 -1"/>

    <!-- Parallel jaws. The jaw joint's value is the opening (gap between the jaw faces, m):
         the right jaw follows it at -1/2 (mimic), the left jaw rides on the right one and
         moves the full opening, so both jaws stay symmetric about the rotate axis. -->
    <joint name="${prefix}jaw_right_mimic" type="prismatic">
      <parent link="${prefix}gripper"/>
      <child link="${prefix}jaw_right"/>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <axis xyz="0 1 0"/>
      <limit lower="${-limits['jaw']['max_position'] / 2}" upper="${-limits['jaw']['min_position'] / 2}"
             velocity="${limits['jaw']['max_velocity'] / 2}" effort="${limits['jaw']['max_effort']}"/>
      <mimic joint="${prefix}jaw" multiplier="-0.5" offset="0"/>
    </joint>
    <joint name="${prefix}jaw" type="prismatic">
      <parent link="${prefix}jaw_right"/>
      <child link="${prefix}jaw_left"/>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <axis xyz="0 1 0"/>
      <limit lower="${limits['jaw']['min_position']}" upper="${limits['jaw']['max_position']}"
             velocity="${limits['jaw']['max_velocity']}" effort="${limits['jaw']['max_effort']}"/>
    </joint>

    <!-- tool0: the jaw tip on the rotate axis, tool_length_mm below the yaw axis; z points
         out of the jaws (approach), x is base_link's y at the zero pose (D-H frame 6). -->
    <link name="${prefix}tool0"/>
    <joint name="${prefix}tool0_fixed" type="fixed">
      <parent link="${prefix}gripper"/>
      <child link="${prefix}tool0"/>
      <xacro:raptor_cad_to_urdf_xyz p="${[0.0, -tool_mm, 0.0]}"/>
      <origin xyz="${raptor_xyz[0]} ${raptor_xyz[1]} ${raptor_xyz[2]}" rpy="${pi} 0 ${pi / 2}"/>
    </joint>
  </xacro:macro>
</robot>
