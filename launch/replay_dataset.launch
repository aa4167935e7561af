<?xml version="1.0"?>
<!-- Plays a dataset (ROS bag, CARMEN .clf/.log, MRPT .rawlog) with /clock; every node of the
     graph uses simulated time. Example:
       roslaunch laser_moving_obstacles replay_dataset.launch input:=/path/to/log.clf rate:=2 -->
<launch>
  <arg name="input" doc="dataset file"/>
  <arg name="rate" default="1.0" doc="playing speed factor"/>
  <arg name="start" default="0.0" doc="s, offset from the first message"/>
  <arg name="duration" default="" doc="s, length of the played window (empty: to the end)"/>
  <arg name="loop" default="false" doc="play again with /clock reset to the start"/>
  <arg name="extra_args" default="" doc="further replay_dataset options, e.g. --topics /scan /tf"/>
  <arg name="ns" default="/" doc="namespace of the played topics"/>

  <param name="/use_sim_time" value="true"/>
  <group ns="$(arg ns)">
    <node pkg="laser_moving_obstacles" type="replay_dataset" name="replay_dataset" output="screen" required="true"
          args="$(eval arg('input') + ' --rate ' + str(arg('rate')) + ' --start ' + str(arg('start')) + (' --duration ' + str(arg('duration')) if str(arg('duration')) else '') + (' --loop' if arg('loop') else '') + ' ' + arg('extra_args'))"/>
  </group>
</launch>
