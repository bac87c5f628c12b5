cmake_minimum_required(VERSION 3.0.2)
project(raptor_viz)

find_package(catkin REQUIRED COMPONENTS geometry_msgs message_generation std_msgs)

catkin_python_setup()

add_message_files(FILES ArmHealth.msg Clearance.msg PairClearance.msg Preview.msg)
generate_messages(DEPENDENCIES geometry_msgs std_msgs)

# rviz asks rospack for the package media_export at every start; Debian 12 packages
# rviz but not media_export, so rospack printed "no such package media_export". Where
# the distribution has none (rospack finds none but ours), the
# workspace's environment gets our stand-in (ros/media_export/package.xml says why).
# Before catkin_package(), which generates the environment hooks.
find_program(MEDIA_EXPORT_ROSPACK rospack)
set(media_export_found 1)
if(MEDIA_EXPORT_ROSPACK)
  execute_process(COMMAND ${MEDIA_EXPORT_ROSPACK} find media_export
                  RESULT_VARIABLE media_export_found OUTPUT_VARIABLE media_export_path
                  ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
  # ours, from a shell whose environment this workspace already set: not the system's
  string(FIND "${media_export_path}" "${PROJECT_SOURCE_DIR}/ros/" media_export_ours)
  if(media_export_ours EQUAL 0)
    set(media_export_found 1)
  endif()
endif()
if(NOT media_export_found EQUAL 0)
  message(STATUS "${PROJECT_NAME}: no media_export package: the environment gets our stand-in")
  catkin_add_env_hooks(99.${PROJECT_NAME}_media_export SHELLS sh DIRECTORY ${PROJECT_SOURCE_DIR}/env-hooks)
  install(DIRECTORY ros DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
endif()

catkin_package(CATKIN_DEPENDS geometry_msgs message_runtime std_msgs)

catkin_install_python(PROGRAMS
  scripts/raptor_fk
  scripts/raptor_sim_publisher
  scripts/raptor_serial_node
  scripts/raptor_emulator
  scripts/raptor_replay
  scripts/raptor_health_markers
  scripts/raptor_watch
  scripts/raptor_state_publisher
  scripts/raptor_tracer
  scripts/raptor_camera
  scripts/raptor_console
  scripts/raptor_calibrate
  scripts/raptor_check_launch
  scripts/raptor_clearance
  scripts/raptor_ik
  scripts/raptor_workspace
  scripts/raptor_preview
  scripts/raptor_align_camera
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)

install(DIRECTORY config docs launch meshes rviz urdf
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}
)

if(CATKIN_ENABLE_TESTING)
  # The pytests (no ROS master) on the catkin route too: `catkin_make run_tests` runs
  # them through the same wrapper as `make test`, which puts dev/ on PYTHONPATH.
  catkin_run_tests_target(pytest unit pytest-unit.xml
    COMMAND "${PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/run-pytest --junitxml=${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-unit.xml"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  find_package(rostest REQUIRED)
  file(GLOB RAPTOR_ROSTESTS RELATIVE ${PROJECT_SOURCE_DIR} test/*.test)
  foreach(rostest_file ${RAPTOR_ROSTESTS})
    add_rostest(${rostest_file})
  endforeach()
endif()
