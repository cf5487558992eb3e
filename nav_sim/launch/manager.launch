<!-- The one nodelet manager that hosts the stack's nodelets (planner, localizer,
     controller, simulator or drivers). Other launch files include this one and load
     their nodelets into $(arg manager). -->
<launch>
  <arg name="manager" default="nav_manager" doc="name of the nodelet manager"/>
  <arg name="num_worker_threads" default="4" doc="callback threads of the manager"/>
  <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen">
    <param name="num_worker_threads" value="$(arg num_worker_threads)"/>
  </node>
</launch>
