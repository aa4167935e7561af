uint8 UNKNOWN=0                 # seen too few times to decide
uint8 STATIC=1
uint8 MOVING=2
uint8 REASON_TOO_YOUNG=0         # UNKNOWN: tracked, measured or moving too briefly to tell
uint8 REASON_DISPLACEMENT=1      # its significant points' displacement over the window (eqs. 11-16)
uint8 REASON_FREE_SPACE_ENTRY=2  # MOVING: it lies where earlier scans saw through
uint8 REASON_STATIC_SURFACE=3    # STATIC: it lies where earlier scans saw a surface
uint8 REASON_GROUP=4             # MOVING with the group it belongs to (a leg of a walking person)
uint8 REASON_PARTS=5             # a person: the state of its parts (legs)
uint8 REASON_HIDDEN=6            # MOVING: unseen in this scan, predicted on its velocity
uint8 REASON_SEEN_IN_PART=7      # not MOVING: cut by the scan's edge, merged, or coming into view
uint32 id                       # stable while the object is tracked (a person: while in view)
uint8 state
float32 confidence              # 0..1
geometry_msgs/Point position    # in the array's header.frame_id
geometry_msgs/Vector3 velocity  # m/s in header.frame_id, the robot's own motion removed
float32[4] velocity_covariance  # row-major 2x2, (m/s)^2
geometry_msgs/Point[] significant_points  # none when no beam saw it in this scan (hidden)
bool[] apparent                 # one per significant point: true where occluded (apparent)
geometry_msgs/Point[] outline   # the simplified polyline (of a person: its parts' outlines in scan order)
uint32 observations             # scans in which it was matched (dim(O) in eq. 16)
float32 displacement            # metres over the current window (||T|| in eq. 16)
time first_seen
MovingObstaclePart[] parts      # a person: its legs, each tracked on its own; empty for one object
uint8 reason                    # the main evidence for `state`, one of REASON_* (docs/detection.md)
