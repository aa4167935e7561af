uint8 UNKNOWN=0                 # seen too few times to decide
uint8 STATIC=1
uint8 MOVING=2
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
