<?xml version="1.0"?>
<!-- The ROV around the arm (docs/clearance.md, "The vehicle"): the boxes and cylinders of a
     vehicle file (config/vehicle/NAME.yaml) as one fixed link, `vehicle`, with a visual
     and a collision element per shape, so that rviz's RobotModel shows the vehicle the
     clearance check uses. The file is the one source of the shapes: raptor_clearance
     reads the same file (src/raptor_viz/clearance/vehicle.py). Both check it first with
     the same rules and the same one line naming the file and the key
     (urdf/raptor_data_checks.xacro raptor_check_vehicle, model/validation.py VEHICLE), so
     that description.launch alone, or a bare xacro, stops at a bad file with that line.

     The shapes are given in base_link, so the link hangs from base_link with the
     identity: it moves with the arm's mount, as the vehicle does. It has no mesh
     visual, so the clearance engine makes no hull of it and never checks it twice.

     Usage (raptor.urdf.xacro, when the xacro arg vehicle names a file):
       <xacro:include filename="vehicle.xacro"/>
       <xacro:raptor_vehicle file="../config/vehicle/generic_workclass.yaml"/>
     file: a path that xacro.load_yaml resolves (relative to the including file, or
     absolute). -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:include filename="raptor_data_checks.xacro"/>
  <xacro:macro name="raptor_vehicle_geometry" params="shape">
    <geometry>
      <xacro:if value="${shape['type'] == 'box'}">
        <box size="${shape['size'][0]} ${shape['size'][1]} ${shape['size'][2]}"/>
      </xacro:if>
      <xacro:if value="${shape['type'] == 'cylinder'}">
        <cylinder radius="${shape['radius']}" length="${shape['length']}"/>
      </xacro:if>
    </geometry>
  </xacro:macro>

  <!-- The shapes `names`, in order. xacro has no loop, but a macro may call itself: on
       each half of the names, so that the calls nest log2(n) deep (10 for 1,000 shapes).
       (One shape, then the rest, nested as deep as the shapes are many: Python's
       recursion limit stopped xacro at about 250 shapes.)
       Between the tags at the shapes' level there is no text, not even a line break
       (the lines break inside the tags): xacro moves every node of a macro's expansion
       into the caller's place, one by one, and each move searches its place among the
       nodes already there. Four whitespace nodes per shape made 1,000 shapes take 7.7 s,
       none take 3 s (test/model/test_data_validation.py builds 1,000). -->
  <xacro:macro name="raptor_vehicle_shapes" params="shapes names"
    ><xacro:if value="${len(names) > 1}"
      ><xacro:raptor_vehicle_shapes shapes="${shapes}" names="${names[:len(names) // 2]}"
      /><xacro:raptor_vehicle_shapes shapes="${shapes}" names="${names[len(names) // 2:]}"
    /></xacro:if
    ><xacro:if value="${len(names) == 1}"
      ><xacro:property name="shape" value="${shapes[names[0]]}"
      /><xacro:property name="origin_xyz"
                        value="${shape['xyz'][0]} ${shape['xyz'][1]} ${shape['xyz'][2]}"
      /><xacro:property name="origin_rpy"
                        value="${shape['rpy'][0]} ${shape['rpy'][1]} ${shape['rpy'][2]}"
      /><visual name="${names[0]}">
        <origin xyz="${origin_xyz}" rpy="${origin_rpy}"/>
        <xacro:raptor_vehicle_geometry shape="${shape}"/>
        <!-- Translucent grey: the arm in front of the vehicle stays visible. Given in
             each visual, so that including this file adds nothing by itself. -->
        <material name="raptor_vehicle">
          <color rgba="0.55 0.58 0.62 0.45"/>
        </material>
      </visual
      ><collision name="${names[0]}">
        <origin xyz="${origin_xyz}" rpy="${origin_rpy}"/>
        <xacro:raptor_vehicle_geometry shape="${shape}"/>
      </collision
    ></xacro:if
  ></xacro:macro>

  <xacro:macro name="raptor_vehicle" params="file">
    <xacro:property name="vehicle_document" value="${xacro.load_yaml(file)}"/>
    <xacro:raptor_data_label path="${file}"/>
    <xacro:raptor_check_vehicle file="${raptor_label}" document="${vehicle_document}"/>
    <xacro:property name="vehicle_data" value="${vehicle_document['vehicle']}"/>
    <xacro:property name="vehicle_shapes" value="${vehicle_data['shapes']}"/>
    <link name="vehicle">
      <xacro:raptor_vehicle_shapes shapes="${vehicle_shapes}"
                                   names="${list(vehicle_shapes.keys())}"/>
    </link>
    <joint name="vehicle_mount" type="fixed">
      <parent link="${vehicle_data['frame']}"/>
      <child link="vehicle"/>
      <origin xyz="0 0 0" rpy="0 0 0"/>
    </joint>
  </xacro:macro>
</robot>
