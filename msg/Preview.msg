# The preview of one target (docs/reach.md, "The preview"): can the arm reach it from the
# measured pose, at which joint values, and what to move. Published by raptor_preview on
# raptor/preview for every target it solves (a click on /clicked_point, a drag of the
# interactive marker raptor_preview). Never a command: nothing moves the arm.

std_msgs/Header header         # stamp: when the target was solved; frame_id: base_link (the target)

# verdict: src/raptor_viz/reach/preview.py's codes
uint8 REACHABLE=0              # a solution within the limits, not in contact
uint8 IN_COLLISION=1           # solutions within the limits, every one in contact (collision_pair)
uint8 OUT_OF_REACH=2           # the links are too short, whatever the limits (out_of_reach_m)
uint8 BLOCKED_BY_LIMIT=3       # the links would reach, the limits do not let them (the joints flagged BLOCKED)
uint8 NO_ANSWER=4              # the newest target has none: refused (not finite, beyond any reach) or its solve failed; text says which, the arrays are empty
uint8 verdict
string text                    # one line for the operator, e.g. "out of reach by 0.500 m"; says "clearance not checked (why)" when it was not
float64 out_of_reach_m         # m from the target to the nearest point the arm can reach; 0 when reached (and with NO_ANSWER)

geometry_msgs/Pose target      # in base_link; the orientation is that of the dragged marker (identity for a click)
bool full_pose                 # true: the target's orientation was asked (a drag), false: its position only (a click)
bool position_only             # true: the answer is for the position only (a click, or a drag whose orientation cannot be reached)
bool has_solution              # true: preview is a solution, and the preview arm (preview/ on tf) shows it
string branch                  # its IK branch (e.g. "front/elbow-b"); "" without a solution

# Per joint, in the order of name (the six arm joints, URDF names); rad.
string[] name
float64[] measured             # the measured pose the target was solved from
float64[] preview              # the best solution; without one: the nearest pose the limits allow
float64[] delta                # preview - measured: what to move; a joint without limits (continuous wrist) the short way, within +-pi
uint8[] level                  # severity (raptor_viz.link.severity): 0 OK, 1 WARN (at or near a limit), 2 ERROR (blocked by its limit)
string[] flag                  # "", "near limit", "at limit", "blocked"

# The clearance of the solution (docs/clearance.md); not checked without coal, or without a solution.
bool clearance_checked
uint8 clearance_level          # severity of the closest pair: 0 OK, 1 WARN (closer than its warning distance), 2 ERROR (contact)
float64 clearance_distance     # m, signed; +inf when not checked
string collision_pair_a        # the closest pair when it is WARN or ERROR, else ""
string collision_pair_b
