<!-- Simulated Hokuyo UTM-30LX (or another preset) publishing live on simulated time (/clock).
     roslaunch laser_moving_obstacles hokuyo_sim.launch world:=corridor_two_people -->
<launch>
  <arg name="world" default="lab_static_robot_moving_obstacle"
       doc="world YAML path or name of a shipped world (config/worlds)"/>
  <arg name="preset" default="" doc="scanner preset: utm30lx, urg04lx, lms111, rplidar_a1, wheelchair_768 (empty: the world's)"/>
  <arg name="seed" default="0" doc="random seed"/>
  <arg name="rate" default="1.0" doc="speed, multiple of real time"/>
  <arg name="duration" default="" doc="seconds of simulated time to run (empty: forever)"/>
  <arg name="time_origin" default="1.0" doc="ROS time (s) of the scenario start"/>
  <arg name="world_frame" default="world"/>
  <arg name="odom_frame" default="odom"/>
  <arg name="base_frame" default="base_link"/>
  <arg name="laser_frame" default="laser"/>
  <arg name="use_sim_time" default="true" doc="set /use_sim_time for the whole graph"/>

  <param name="use_sim_time" value="$(arg use_sim_time)"/>
  <!-- topics are relative: include this file inside a <group ns="..."> to move them -->
  <node name="hokuyo_sim" pkg="laser_moving_obstacles" type="hokuyo_sim" output="screen" required="true"
        args="--world '$(arg world)' --preset '$(arg preset)' --seed $(arg seed) --rate $(arg rate)
              --duration '$(arg duration)' --time-origin $(arg time_origin)
              --world-frame $(arg world_frame) --odom-frame $(arg odom_frame)
              --base-frame $(arg base_frame) --laser-frame $(arg laser_frame)"/>
</launch>
