<?xml version="1.0"?>
<!--
  Checks of the model files that urdf/raptor_macro.xacro reads (kinematics.yaml,
  joint_limits.yaml, collision.yaml), so that a bad file stops xacro (exit 2) with one
  line naming the file and the key, before any URDF is written:

    error: config/raptor/joint_limits.yaml: joint_limits.elbow_pivot.min_position must be below max_position (0.0), not 2.0943951023931953

  The rules and their wording are those of src/raptor_viz/model/validation.py, which the
  Python side applies; test/model/test_data_validation.py runs both on every case of its
  table and requires the same line. xacro itself adds lines below it (where it was).

  Each macro gets the value's container and key (parent, key) rather than the value:
  xacro reads a string that looks like a number, passed as a macro parameter, as that
  number, and "1.5" in a file is not 1.5. path is the value's key path as messages show it.
-->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">

  <!-- The joints and links the macro builds, which the files must describe. -->
  <xacro:property name="raptor_revolute_joints" value="${['shoulder_azimuth', 'shoulder_elevation', 'elbow_pivot', 'wrist_pitch', 'wrist_yaw', 'wrist_rotate']}"/>
  <xacro:property name="raptor_prismatic_joints" value="${['jaw']}"/>
  <xacro:property name="raptor_links" value="${['base_link', 'azimuth', 'upper_arm', 'forearm', 'wrist_pitch', 'wrist_yaw', 'gripper', 'jaw_left', 'jaw_right']}"/>
  <xacro:property name="raptor_limit_keys" value="${['has_position_limits', 'min_position', 'max_position', 'has_velocity_limits', 'max_velocity', 'has_acceleration_limits', 'max_acceleration', 'has_effort_limits', 'max_effort']}"/>
  <!-- The bounds of places and angles (src/raptor_viz/model/validation.py's
       VEHICLE_EXTENT_M and VEHICLE_ANGLE_RAD, which camera/mount.py uses too): no vehicle
       part, and no camera, is farther than 20 m from its frame on any axis, and an angle
       is within a full turn either way. The table tests' bound cases compare the lines. -->
  <xacro:property name="raptor_extent_m" value="20.0"/>
  <xacro:property name="raptor_angle_rad" value="${2 * pi}"/>

  <!-- A file as messages name it: raptor.urdf.xacro gives the package's own files
       relative to urdf/ (../config/...); people read them relative to the package. -->
  <xacro:macro name="raptor_data_label" params="path">
    <xacro:property name="raptor_label" scope="parent" value="${path[3:] if path.startswith('../config/') else path}"/>
  </xacro:macro>

  <!-- Stops xacro with `line` unless ok. -->
  <xacro:macro name="raptor_require" params="ok line">
    <xacro:unless value="${ok}">${xacro.fatal(line)}</xacro:unless>
  </xacro:macro>

  <!-- parent[key] exists (an item of a list whose length was checked always does). -->
  <xacro:macro name="raptor_check_present" params="file path parent key">
    <xacro:raptor_require ok="${key in parent if python.isinstance(parent, dict) else True}"
                          line="${file}: ${path} is missing"/>
  </xacro:macro>

  <!-- parent[key] is a mapping whose keys are all in `known`. -->
  <xacro:macro name="raptor_check_mapping" params="file path parent key known">
    <xacro:raptor_require ok="${python.isinstance(parent[key], dict)}"
                          line="${file}: ${path + ' ' if path else ''}must be a mapping of keys, not ${python.repr(parent[key])}"/>
    <xacro:property name="unknown" value="${[k for k in parent[key] if k not in known]}"/>
    <xacro:raptor_require ok="${not unknown}"
                          line="${file}: ${path + '.' if path else ''}${unknown[0] if unknown else ''} is not a known key (known: ${', '.join(known)})"/>
  </xacro:macro>

  <!-- A finite number; positive: > 0; minimum: >= it, maximum: <= it ('': none). unit:
       shown with a range error. The first problem is found by one expression (each part
       is evaluated only if those before it found nothing): one macro per number keeps
       xacro fast. -->
  <xacro:macro name="raptor_check_number" params="file path parent key unit:='' positive:=False minimum:='' maximum:=''">
    <xacro:property name="problem" lazy_eval="false" value="${
        'is missing' if python.isinstance(parent, dict) and key not in parent else
        'must be a number, not ' + python.repr(parent[key]) if python.type(parent[key]) not in (int, float) else
        'must be finite, not ' + python.repr(parent[key]) if not math.isfinite(parent[key]) else
        'must be positive, not ' + python.repr(parent[key]) + (' (' + unit + ')' if unit else '') if positive and not parent[key] > 0 else
        'must be at least %g, not %s%s' % (minimum, python.repr(parent[key]), ' (' + unit + ')' if unit else '') if minimum != '' and parent[key] &lt; minimum else
        'must be at most %g, not %s%s' % (maximum, python.repr(parent[key]), ' (' + unit + ')' if unit else '') if maximum != '' and parent[key] > maximum else
        ''}"/>
    <xacro:unless value="${problem == ''}">${xacro.fatal(file + ': ' + path + ' ' + problem)}</xacro:unless>
  </xacro:macro>

  <xacro:macro name="raptor_check_flag" params="file path parent key">
    <xacro:property name="problem" lazy_eval="false" value="${
        'is missing' if key not in parent else
        'must be true or false, not ' + python.repr(parent[key]) if python.type(parent[key]) != bool else
        ''}"/>
    <xacro:unless value="${problem == ''}">${xacro.fatal(file + ': ' + path + ' ' + problem)}</xacro:unless>
  </xacro:macro>

  <!-- A list of `length` items (what: how they are called); callers check the items. -->
  <xacro:macro name="raptor_check_list" params="file path parent key length what">
    <xacro:property name="problem" lazy_eval="false" value="${
        'is missing' if python.isinstance(parent, dict) and key not in parent else
        'must be a list of %d %s, not %s' % (length, what, python.repr(parent[key]))
            if not (python.isinstance(parent[key], list) and len(parent[key]) == length) else
        ''}"/>
    <xacro:unless value="${problem == ''}">${xacro.fatal(file + ': ' + path + ' ' + problem)}</xacro:unless>
  </xacro:macro>

  <xacro:macro name="raptor_check_vector_mm" params="file path parent key">
    <xacro:raptor_check_list file="${file}" path="${path}" parent="${parent}" key="${key}" length="3" what="numbers"/>
    <xacro:raptor_check_number file="${file}" path="${path}[0]" parent="${parent[key]}" key="0" unit="mm"/>
    <xacro:raptor_check_number file="${file}" path="${path}[1]" parent="${parent[key]}" key="1" unit="mm"/>
    <xacro:raptor_check_number file="${file}" path="${path}[2]" parent="${parent[key]}" key="2" unit="mm"/>
  </xacro:macro>

  <!-- A mapping keyed by exactly `names` (what: how a stranger is called); each value
       checked by the macro named `entry` (params file path parent key). -->
  <xacro:macro name="raptor_check_names" params="file path parent key names what entry">
    <xacro:raptor_require ok="${python.isinstance(parent[key], dict)}"
                          line="${file}: ${path} must be a mapping of keys, not ${python.repr(parent[key])}"/>
    <xacro:property name="unknown" value="${[k for k in parent[key] if k not in names]}"/>
    <xacro:raptor_require ok="${not unknown}"
                          line="${file}: ${path}.${unknown[0] if unknown else ''} ${what}"/>
    <xacro:raptor_check_each file="${file}" path="${path}" parent="${parent[key]}" names="${names}" entry="${entry}"/>
  </xacro:macro>

  <xacro:macro name="raptor_check_each" params="file path parent names entry">
    <xacro:if value="${names}">
      <xacro:raptor_check_present file="${file}" path="${path}.${names[0]}" parent="${parent}" key="${names[0]}"/>
      <xacro:call macro="${entry}" file="${file}" path="${path}.${names[0]}" parent="${parent}" key="${names[0]}"/>
      <xacro:raptor_check_each file="${file}" path="${path}" parent="${parent}" names="${names[1:]}" entry="${entry}"/>
    </xacro:if>
  </xacro:macro>

  <!-- kinematics.yaml ============================================================== -->
  <xacro:macro name="raptor_check_offset" params="file path parent key">
    <xacro:raptor_check_vector_mm file="${file}" path="${path}" parent="${parent}" key="${key}"/>
  </xacro:macro>

  <xacro:macro name="raptor_check_kinematics" params="file document">
    <xacro:property name="root" value="${dict([('', document)])}"/>
    <xacro:raptor_check_mapping file="${file}" path="" parent="${root}" key="" known="${['cad_frame', 'joint_offsets_mm', 'tool_length_mm']}"/>
    <xacro:raptor_check_present file="${file}" path="cad_frame" parent="${document}" key="cad_frame"/>
    <xacro:raptor_check_mapping file="${file}" path="cad_frame" parent="${document}" key="cad_frame" known="${['unit_m', 'to_urdf']}"/>
    <xacro:property name="frame" value="${document['cad_frame']}"/>
    <xacro:raptor_check_number file="${file}" path="cad_frame.unit_m" parent="${frame}" key="unit_m" unit="m" positive="True"/>
    <xacro:raptor_check_list file="${file}" path="cad_frame.to_urdf" parent="${frame}" key="to_urdf" length="3" what="rows"/>
    <xacro:property name="m" value="${frame['to_urdf']}"/>
    <xacro:raptor_check_row file="${file}" path="cad_frame.to_urdf[0]" parent="${m}" key="0"/>
    <xacro:raptor_check_row file="${file}" path="cad_frame.to_urdf[1]" parent="${m}" key="1"/>
    <xacro:raptor_check_row file="${file}" path="cad_frame.to_urdf[2]" parent="${m}" key="2"/>
    <!-- 1e-9: validation.ROTATION_TOLERANCE; the table test compares the two on this case. -->
    <xacro:property name="orthonormal" value="${python.all(math.fabs(m[i][0] * m[j][0] + m[i][1] * m[j][1] + m[i][2] * m[j][2] - (1 if i == j else 0)) &lt;= 1e-9 for i in (0, 1, 2) for j in (0, 1, 2))}"/>
    <xacro:property name="determinant" value="${m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])}"/>
    <xacro:raptor_require ok="${orthonormal and math.fabs(determinant - 1.0) &lt;= 1e-9}"
                          line="${file}: cad_frame.to_urdf must be a rotation matrix (orthonormal rows, determinant +1), not ${python.repr(m)}"/>
    <xacro:raptor_check_present file="${file}" path="joint_offsets_mm" parent="${document}" key="joint_offsets_mm"/>
    <xacro:raptor_check_names file="${file}" path="joint_offsets_mm" parent="${document}" key="joint_offsets_mm"
                              names="${raptor_revolute_joints}" what="is not a revolute joint of joints.yaml" entry="raptor_check_offset"/>
    <xacro:raptor_check_number file="${file}" path="tool_length_mm" parent="${document}" key="tool_length_mm" unit="mm" positive="True"/>
  </xacro:macro>

  <xacro:macro name="raptor_check_row" params="file path parent key">
    <xacro:raptor_check_list file="${file}" path="${path}" parent="${parent}" key="${key}" length="3" what="numbers"/>
    <xacro:raptor_check_number file="${file}" path="${path}[0]" parent="${parent[key]}" key="0"/>
    <xacro:raptor_check_number file="${file}" path="${path}[1]" parent="${parent[key]}" key="1"/>
    <xacro:raptor_check_number file="${file}" path="${path}[2]" parent="${parent[key]}" key="2"/>
  </xacro:macro>

  <!-- joint_limits.yaml ============================================================ -->
  <!-- One joint_limits_interface group: the flag, then its values, given exactly when
       the flag is true. needed: why the flag must be true ('': it may be false). -->
  <xacro:macro name="raptor_check_limit_group" params="file path entry kind flag values quantity needed">
    <xacro:raptor_check_flag file="${file}" path="${path}.${flag}" parent="${entry}" key="${flag}"/>
    <xacro:raptor_require ok="${needed == '' or entry[flag]}" line="${file}: ${path}.${flag} must be true: ${needed}"/>
    <xacro:raptor_require ok="${flag != 'has_position_limits' or entry[flag] or kind == 'revolute'}"
                          line="${file}: ${path}.${flag} must be true for a ${kind} joint: only a revolute joint can turn without limits"/>
    <xacro:property name="unit" value="${dict(revolute=dict(position='rad', velocity='rad/s', acceleration='rad/s^2', effort='N m'), prismatic=dict(position='m', velocity='m/s', acceleration='m/s^2', effort='N'))[kind][quantity]}"/>
    <xacro:raptor_check_limit_values file="${file}" path="${path}" entry="${entry}" flag="${flag}" values="${values}" unit="${unit}" positive="${quantity != 'position'}"/>
  </xacro:macro>

  <xacro:macro name="raptor_check_limit_values" params="file path entry flag values unit positive">
    <xacro:if value="${values}">
      <xacro:if value="${entry[flag]}">
        <xacro:raptor_check_number file="${file}" path="${path}.${values[0]}" parent="${entry}" key="${values[0]}" unit="${unit}" positive="${positive}"/>
      </xacro:if>
      <xacro:unless value="${entry[flag]}">
        <xacro:raptor_require ok="${values[0] not in entry}" line="${file}: ${path}.${values[0]} must not be given while ${flag} is false"/>
      </xacro:unless>
      <xacro:raptor_check_limit_values file="${file}" path="${path}" entry="${entry}" flag="${flag}" values="${values[1:]}" unit="${unit}" positive="${positive}"/>
    </xacro:if>
  </xacro:macro>

  <xacro:macro name="raptor_check_joint_limit" params="file path parent key">
    <xacro:property name="kind" value="${'revolute' if key in raptor_revolute_joints else 'prismatic'}"/>
    <xacro:raptor_check_mapping file="${file}" path="${path}" parent="${parent}" key="${key}" known="${raptor_limit_keys}"/>
    <xacro:property name="entry" value="${parent[key]}"/>
    <xacro:raptor_check_limit_group file="${file}" path="${path}" entry="${entry}" kind="${kind}" quantity="position"
                                    flag="has_position_limits" values="${['min_position', 'max_position']}" needed=""/>
    <xacro:raptor_check_limit_group file="${file}" path="${path}" entry="${entry}" kind="${kind}" quantity="velocity"
                                    flag="has_velocity_limits" values="${['max_velocity']}"
                                    needed="a URDF joint needs max_velocity, and the health checks' jump test uses it"/>
    <xacro:raptor_check_limit_group file="${file}" path="${path}" entry="${entry}" kind="${kind}" quantity="acceleration"
                                    flag="has_acceleration_limits" values="${['max_acceleration']}" needed=""/>
    <xacro:raptor_check_limit_group file="${file}" path="${path}" entry="${entry}" kind="${kind}" quantity="effort"
                                    flag="has_effort_limits" values="${['max_effort']}" needed="a URDF joint needs max_effort"/>
    <xacro:raptor_require ok="${not entry['has_position_limits'] or entry['min_position'] &lt; entry['max_position']}"
                          line="${file}: ${path}.min_position must be below max_position (${python.repr(entry.get('max_position'))}), not ${python.repr(entry.get('min_position'))}"/>
  </xacro:macro>

  <xacro:macro name="raptor_check_joint_limits" params="file document">
    <xacro:property name="root" value="${dict([('', document)])}"/>
    <xacro:raptor_check_mapping file="${file}" path="" parent="${root}" key="" known="${['joint_limits']}"/>
    <xacro:raptor_check_present file="${file}" path="joint_limits" parent="${document}" key="joint_limits"/>
    <xacro:raptor_check_names file="${file}" path="joint_limits" parent="${document}" key="joint_limits"
                              names="${raptor_revolute_joints + raptor_prismatic_joints}" what="is not a joint of joints.yaml"
                              entry="raptor_check_joint_limit"/>
  </xacro:macro>

  <!-- mesh_rpy: empty, or three numbers (roll pitch yaw, rad); not a file, but read
       here with the files, before anything is built. -->
  <xacro:macro name="raptor_check_mesh_rpy" params="text">
    <xacro:property name="words" value="${str(text).split()}"/>
    <xacro:raptor_require ok="${not words or (len(words) == 3 and python.all(python.all(c in '0123456789.+-eE' for c in w) and python.any(c.isdigit() for c in w) for w in words))}"
                          line="mesh_rpy must be three numbers, roll pitch yaw in radians (e.g. '0 0 -1.5707963267948966'), not ${python.repr(str(text))}"/>
  </xacro:macro>

  <!-- collision.yaml =============================================================== -->
  <xacro:macro name="raptor_check_cylinder" params="file path parent key">
    <xacro:raptor_check_mapping file="${file}" path="${path}" parent="${parent}" key="${key}" known="${['p0_mm', 'p1_mm', 'radius_mm']}"/>
    <xacro:property name="shape" value="${parent[key]}"/>
    <xacro:raptor_check_vector_mm file="${file}" path="${path}.p0_mm" parent="${shape}" key="p0_mm"/>
    <xacro:raptor_check_vector_mm file="${file}" path="${path}.p1_mm" parent="${shape}" key="p1_mm"/>
    <xacro:raptor_check_number file="${file}" path="${path}.radius_mm" parent="${shape}" key="radius_mm" unit="mm" positive="True"/>
    <xacro:raptor_require ok="${list(shape['p0_mm']) != list(shape['p1_mm'])}"
                          line="${file}: ${path}.p1_mm must differ from p0_mm: a cylinder needs an axis"/>
  </xacro:macro>

  <xacro:macro name="raptor_check_collision" params="file document">
    <xacro:property name="root" value="${dict([('', document)])}"/>
    <xacro:raptor_check_mapping file="${file}" path="" parent="${root}" key="" known="${['collision']}"/>
    <xacro:raptor_check_present file="${file}" path="collision" parent="${document}" key="collision"/>
    <xacro:raptor_check_names file="${file}" path="collision" parent="${document}" key="collision"
                              names="${raptor_links}" what="is not a link of the arm" entry="raptor_check_cylinder"/>
  </xacro:macro>
  <!-- config/camera/*.yaml (a camera mount, urdf/camera.xacro) ========================= -->
  <!-- The rules and wording of src/raptor_viz/camera/mount.py (SCHEMA);
       test/camera/test_mount.py runs both on every case of its table. -->
  <xacro:macro name="raptor_check_text" params="file path parent key identifier:=False">
    <xacro:property name="problem" lazy_eval="false" value="${
        'is missing' if key not in parent else
        'must be a text, not ' + python.repr(parent[key]) if not python.isinstance(parent[key], str) else
        'must not be empty' if not parent[key].strip() else
        'must be a name of letters, digits and _, not ' + python.repr(parent[key])
            if identifier and not (parent[key].isascii() and (parent[key][0].isalpha() or parent[key][0] == '_')
                                   and python.all(c.isalnum() or c == '_' for c in parent[key])) else
        ''}"/>
    <xacro:unless value="${problem == ''}">${xacro.fatal(file + ': ' + path + ' ' + problem)}</xacro:unless>
  </xacro:macro>

  <!-- Three numbers within -bound .. bound (unit). -->
  <xacro:macro name="raptor_check_vector" params="file path parent key unit bound">
    <xacro:raptor_check_list file="${file}" path="${path}" parent="${parent}" key="${key}" length="3" what="numbers"/>
    <xacro:raptor_check_number file="${file}" path="${path}[0]" parent="${parent[key]}" key="0" unit="${unit}" minimum="${-bound}" maximum="${bound}"/>
    <xacro:raptor_check_number file="${file}" path="${path}[1]" parent="${parent[key]}" key="1" unit="${unit}" minimum="${-bound}" maximum="${bound}"/>
    <xacro:raptor_check_number file="${file}" path="${path}[2]" parent="${parent[key]}" key="2" unit="${unit}" minimum="${-bound}" maximum="${bound}"/>
  </xacro:macro>

  <!-- links: the links camera.parent may name (the URDF's; vehicle always: without a
       vehicle it means base_link). -->
  <xacro:macro name="raptor_check_camera_mount" params="file document links">
    <xacro:property name="root" value="${dict([('', document)])}"/>
    <xacro:raptor_check_mapping file="${file}" path="" parent="${root}" key="" known="${['camera']}"/>
    <xacro:raptor_check_present file="${file}" path="camera" parent="${document}" key="camera"/>
    <xacro:raptor_check_mapping file="${file}" path="camera" parent="${document}" key="camera" known="${['parent', 'xyz', 'rpy', 'source']}"/>
    <xacro:property name="mount" value="${document['camera']}"/>
    <xacro:raptor_check_text file="${file}" path="camera.parent" parent="${mount}" key="parent" identifier="True"/>
    <xacro:raptor_check_present file="${file}" path="camera.xyz" parent="${mount}" key="xyz"/>
    <xacro:raptor_check_vector file="${file}" path="camera.xyz" parent="${mount}" key="xyz" unit="m" bound="${raptor_extent_m}"/>
    <xacro:raptor_check_present file="${file}" path="camera.rpy" parent="${mount}" key="rpy"/>
    <xacro:raptor_check_vector file="${file}" path="camera.rpy" parent="${mount}" key="rpy" unit="rad" bound="${raptor_angle_rad}"/>
    <xacro:raptor_check_text file="${file}" path="camera.source" parent="${mount}" key="source"/>
    <xacro:raptor_require ok="${mount['parent'] in links}"
                          line="${file}: camera.parent ${python.repr(mount['parent'])} is not a link of the URDF (links: ${', '.join(links)})"/>
  </xacro:macro>

  <!-- config/vehicle/*.yaml (urdf/vehicle.xacro) =================================== -->
  <!-- The rules and wording of src/raptor_viz/model/validation.py's VEHICLE (through
       model/schema.py); test/model/test_data_validation.py runs both on every vehicle
       case of its table. Unlike the checks above, these are functions (properties whose
       value is a lambda), each returning '' or "key.path what is wrong", and the whole
       file is checked by one expression: a vehicle may have 1,000 shapes, and one macro
       per number would be some 20,000 macro calls, and a macro per shape a recursion as
       deep as the shapes are many. Each part of an `or` chain is evaluated only if those
       before it found nothing, so a check never reads a key before its container is
       known to hold it; the shapes are checked one by one, each on its own, and the
       first one found wrong (in the file's order) is the one reported. -->
  <!-- schema.key_path: a list index (a YAML integer key too) is [i], a key .key -->
  <xacro:property name="raptor_key" value="${lambda path, key:
      path + ('[%d]' % key if python.type(key) == int else ('.' if path else '') + str(key))}"/>
  <xacro:property name="raptor_at" value="${lambda path, problem: (path + ' ' if path else '') + problem}"/>
  <xacro:property name="raptor_missing" value="${lambda path, mapping, key:
      raptor_at(raptor_key(path, key), 'is missing') if key not in mapping else ''}"/>
  <!-- schema.Section's first checks: a mapping, and no key it does not know -->
  <xacro:property name="raptor_keys_problem" value="${lambda path, value, known:
      raptor_at(path, 'must be a mapping of keys, not ' + python.repr(value)) if not python.isinstance(value, dict) else
      ([raptor_at(raptor_key(path, k), 'is not a known key (known: %s)' % ', '.join(known))
        for k in value if k not in known] + [''])[0]}"/>
  <!-- schema.Number: unit ('' none); minimum, maximum (None: none) -->
  <xacro:property name="raptor_number_problem" value="${lambda path, value, unit, positive, minimum, maximum:
      raptor_at(path, 'must be a number, not ' + python.repr(value)) if python.type(value) not in (int, float) else
      raptor_at(path, 'must be finite, not ' + python.repr(value)) if not math.isfinite(value) else
      raptor_at(path, 'must be positive, not %s%s' % (python.repr(value), ' (%s)' % unit if unit else '')) if positive and not value > 0 else
      raptor_at(path, 'must be at least %g, not %s%s' % (minimum, python.repr(value), ' (%s)' % unit if unit else '')) if minimum is not None and value &lt; minimum else
      raptor_at(path, 'must be at most %g, not %s%s' % (maximum, python.repr(value), ' (%s)' % unit if unit else '')) if maximum is not None and value > maximum else
      ''}"/>
  <!-- schema.List of 3 numbers, each a schema.Number as above -->
  <xacro:property name="raptor_vector_problem" value="${lambda path, value, unit, positive, minimum, maximum:
      raptor_at(path, 'must be a list of 3 numbers, not ' + python.repr(value))
          if not (python.isinstance(value, list) and len(value) == 3) else
      ([p for p in [raptor_number_problem(raptor_key(path, i), value[i], unit, positive, minimum, maximum)
                    for i in (0, 1, 2)] if p] + [''])[0]}"/>
  <!-- schema.IDENTIFIER: [A-Za-z_][A-Za-z0-9_]* -->
  <xacro:property name="raptor_is_name" value="${lambda text:
      python.isinstance(text, str) and text != '' and text.isascii() and (text[0].isalpha() or text[0] == '_')
      and python.all(c.isalnum() or c == '_' for c in text)}"/>
  <!-- schema.Text -->
  <xacro:property name="raptor_text_problem" value="${lambda path, value:
      raptor_at(path, 'must be a text, not ' + python.repr(value)) if not python.isinstance(value, str) else
      raptor_at(path, 'must not be empty') if not value.strip() else ''}"/>
  <!-- A required key and its rule: rule(path, value) -->
  <xacro:property name="raptor_field_problem" value="${lambda path, mapping, key, rule:
      raptor_missing(path, mapping, key) or rule(raptor_key(path, key), mapping[key])}"/>

  <!-- validation.VEHICLE_SHAPES: type -> its size keys, each a size (m) -->
  <xacro:property name="raptor_vehicle_sizes" value="${dict(box=['size'], cylinder=['radius', 'length'])}"/>
  <xacro:property name="raptor_vehicle_size" value="${lambda path, value:
      raptor_number_problem(path, value, 'm', True, None, raptor_extent_m)}"/>
  <xacro:property name="raptor_vehicle_box_size" value="${lambda path, value:
      raptor_vector_problem(path, value, 'm', True, None, raptor_extent_m)}"/>
  <!-- A shape: validation's Variant('type', ...) of the size keys and _SHAPE_POSE -->
  <xacro:property name="raptor_vehicle_shape_problem" value="${lambda path, shape:
      raptor_at(path, 'must be a mapping of keys, not ' + python.repr(shape)) if not python.isinstance(shape, dict) else
      raptor_missing(path, shape, 'type') or
      (raptor_at(raptor_key(path, 'type'), 'must be one of box, cylinder, not ' + python.repr(shape['type']))
          if not (python.type(shape['type']) == str and shape['type'] in raptor_vehicle_sizes) else '') or
      raptor_keys_problem(path, shape, ['type'] + raptor_vehicle_sizes[shape['type']] + ['xyz', 'rpy', 'source']) or
      (raptor_field_problem(path, shape, 'size', raptor_vehicle_box_size) if shape['type'] == 'box' else
       raptor_field_problem(path, shape, 'radius', raptor_vehicle_size) or
       raptor_field_problem(path, shape, 'length', raptor_vehicle_size)) or
      raptor_field_problem(path, shape, 'xyz', lambda p, v: raptor_vector_problem(p, v, 'm', False, -raptor_extent_m, raptor_extent_m)) or
      raptor_field_problem(path, shape, 'rpy', lambda p, v: raptor_vector_problem(p, v, 'rad', False, -raptor_angle_rad, raptor_angle_rad)) or
      raptor_field_problem(path, shape, 'source', raptor_text_problem)}"/>
  <!-- vehicle.shapes: schema.Named, not empty, each key a name -->
  <xacro:property name="raptor_vehicle_shapes_problem" value="${lambda path, shapes:
      raptor_at(path, 'must be a mapping of keys, not ' + python.repr(shapes)) if not python.isinstance(shapes, dict) else
      raptor_at(path, 'must not be empty') if not shapes else
      ([p for p in [raptor_vehicle_shape_problem(raptor_key(path, k), shapes[k]) if raptor_is_name(k)
                    else raptor_at(raptor_key(path, k), 'is not a name of letters, digits and _') for k in shapes]
        if p] + [''])[0]}"/>
  <!-- vehicle.altimeter: validation.VEHICLE_ALTIMETER (frame_id optional) -->
  <xacro:property name="raptor_vehicle_altimeter_problem" value="${lambda path, altimeter:
      raptor_keys_problem(path, altimeter, ['offset_m', 'source', 'frame_id']) or
      raptor_field_problem(path, altimeter, 'offset_m', lambda p, v: raptor_number_problem(p, v, 'm', False, -raptor_extent_m, raptor_extent_m)) or
      raptor_field_problem(path, altimeter, 'source', raptor_text_problem) or
      (raptor_text_problem(raptor_key(path, 'frame_id'), altimeter['frame_id']) if 'frame_id' in altimeter else '')}"/>
  <!-- The whole file: validation.VEHICLE -->
  <xacro:property name="raptor_vehicle_problem" value="${lambda document:
      raptor_keys_problem('', document, ['vehicle']) or raptor_missing('', document, 'vehicle') or
      raptor_keys_problem('vehicle', document['vehicle'], ['name', 'frame', 'shapes', 'altimeter']) or
      raptor_field_problem('vehicle', document['vehicle'], 'name', raptor_text_problem) or
      raptor_field_problem('vehicle', document['vehicle'], 'frame', raptor_text_problem) or
      raptor_field_problem('vehicle', document['vehicle'], 'shapes', raptor_vehicle_shapes_problem) or
      (raptor_vehicle_altimeter_problem('vehicle.altimeter', document['vehicle']['altimeter'])
          if 'altimeter' in document['vehicle'] else '') or
      ('vehicle.frame must be base_link (the arm\'s mount frame, in which the shapes are given), not '
          + python.repr(document['vehicle']['frame']) if document['vehicle']['frame'] != 'base_link' else '')}"/>

  <!-- Stops xacro with the file's first problem (file: as messages name it). -->
  <xacro:macro name="raptor_check_vehicle" params="file document">
    <xacro:property name="problem" lazy_eval="false" value="${raptor_vehicle_problem(document)}"/>
    <xacro:unless value="${problem == ''}">${xacro.fatal(file + ': ' + problem)}</xacro:unless>
  </xacro:macro>
</robot>
