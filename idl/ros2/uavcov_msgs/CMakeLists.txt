# uavcov's wire types for ROS 2 (ament), built in a ROS 2 workspace, not by uavcov's own build:
#   cp -r idl/ros2/uavcov_msgs ~/ws/src/ && cd ~/ws && colcon build --packages-select uavcov_msgs
# UavState and BeliefSnapshot are keyed topics in uavcov; a .msg file cannot say so, hence their
# .idl files with @key (ROS 2 Jazzy or later with rmw_fastrtps_cpp reads them as keyed).
cmake_minimum_required(VERSION 3.8)
project(uavcov_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/Vec2.msg"
  "msg/PathBrief.msg"
  "msg/TargetBrief.msg"
  "msg/UavBrief.msg"
  "msg/LinkModel.msg"
  "msg/Mission.msg"
  "msg/TerrainGrid.msg"
  "msg/Observation.msg"
  "msg/CameraFrame.msg"
  "msg/Count.msg"
  "msg/UavState.idl"
  "msg/Clock.msg"
  "msg/TargetBelief.msg"
  "msg/LinkReceipt.msg"
  "msg/BeliefSnapshot.idl"
  "msg/TargetTruth.msg"
  "msg/TruthFrame.msg"
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
