# One tracked piece of an obstacle seen in parts: a leg of a person.
uint32 id                       # the piece's own track id (it may change as a leg hides and reappears)
uint8 state                     # MovingObstacle's UNKNOWN, STATIC or MOVING, by the piece's own track
uint8 reason                    # MovingObstacle's REASON_*: the main evidence for `state`
geometry_msgs/Point position    # in the array's header.frame_id
geometry_msgs/Point[] outline   # its simplified polyline; none when no beam saw it in this scan (hidden)
