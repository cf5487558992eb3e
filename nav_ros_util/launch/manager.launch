<!-- The one nodelet manager that hosts the stack's nodelets (planner, localizer,
     controller, simulator or drivers). Other launch files include this one and load
     their nodelets into $(arg manager).
     NAV_MANAGER_PREFIX (environment, optional) is put in front of the manager's command:
     scripts/sanitize.sh sets it to preload the sanitizer runtime, and
     NAV_MANAGER_PREFIX="valgrind" runs it under valgrind the manager. -->
<launch>
  <arg name="manager" default="nav_manager" doc="name of the nodelet manager"/>
  <arg name="num_worker_threads" default="4" doc="callback threads of the manager"/>
  <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"
        launch-prefix="$(optenv NAV_MANAGER_PREFIX)">
    <param name="num_worker_threads" value="$(arg num_worker_threads)"/>
  </node>
</launch>
