# One object of the simulated world at the stamp of a scan (the simulator's ground truth).
uint32 id                       # the world's id of the object
string kind                     # its shape as the world file names it: wall, box, circle, person, ...
geometry_msgs/Point position    # m, its centre, in the array's header.frame_id (the world frame)
geometry_msgs/Vector3 velocity  # m/s
bool moving                     # whether it moves at this stamp
uint32 beams                    # beams of this scan that hit it (0: hidden)
float32 displacement            # m it moved over the simulator's displacement window
time first_seen                 # when it appeared in the world
geometry_msgs/Point[] outline   # m, its outline, in the world frame
