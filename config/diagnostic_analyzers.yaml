# diagnostic_aggregator's view of raptor_viz (docs/reliability.md). GENERATED from
# src/raptor_viz/display/liveness.py (PARTS) and config/raptor/liveness.yaml
# (silent_after_s) by `python3 -m raptor_viz_dev.analyzers`: do not edit.
# Load it as the aggregator's parameters, e.g. on Noetic:
#   rosparam load $(rospack find raptor_viz)/config/diagnostic_analyzers.yaml /diagnostic_aggregator
#   rosrun diagnostic_aggregator aggregator_node
analyzers:
  raptor:
    type: diagnostic_aggregator/AnalyzerGroup
    path: Raptor
    analyzers:
      raptor_serial_node:
        type: diagnostic_aggregator/GenericAnalyzer
        path: raptor_serial_node
        find_and_remove_prefix: 'raptor_serial_node: '
        timeout: 1.5
      raptor_state_publisher:
        type: diagnostic_aggregator/GenericAnalyzer
        path: raptor_state_publisher
        find_and_remove_prefix: 'raptor_state_publisher: '
        timeout: 1.5
      raptor_health_markers:
        type: diagnostic_aggregator/GenericAnalyzer
        path: raptor_health_markers
        find_and_remove_prefix: 'raptor_health_markers: '
        timeout: 1.5
      raptor_clearance:
        type: diagnostic_aggregator/GenericAnalyzer
        path: raptor_clearance
        find_and_remove_prefix: 'raptor_clearance: '
        timeout: 1.5
      raptor_preview:
        type: diagnostic_aggregator/GenericAnalyzer
        path: raptor_preview
        find_and_remove_prefix: 'raptor_preview: '
        timeout: 1.5
      raptor_preview_state_publisher:
        type: diagnostic_aggregator/GenericAnalyzer
        path: raptor_preview_state_publisher
        find_and_remove_prefix: 'raptor_preview_state_publisher: '
        timeout: 1.5
      raptor_command_state_publisher:
        type: diagnostic_aggregator/GenericAnalyzer
        path: raptor_command_state_publisher
        find_and_remove_prefix: 'raptor_command_state_publisher: '
        timeout: 1.5
      raptor_camera:
        type: diagnostic_aggregator/GenericAnalyzer
        path: raptor_camera
        find_and_remove_prefix: 'raptor_camera: '
        timeout: 1.5
      raptor_tracer:
        type: diagnostic_aggregator/GenericAnalyzer
        path: raptor_tracer
        find_and_remove_prefix: 'raptor_tracer: '
        timeout: 1.5
      raptor_watch:
        type: diagnostic_aggregator/GenericAnalyzer
        path: raptor_watch
        find_and_remove_prefix: 'raptor_watch: '
        timeout: 1.5
