<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<!-- The uavcov wire types as a ROS 2 interface package: with it, ROS 2 tools read a uavcov team
     started with the ros2-names option (docs/interop.md). Kept in step with idl/uavcov.idl by the
     ros2_msgs_match_idl test. -->
<package format="3">
  <name>uavcov_msgs</name>
  <version>0.1.0</version>
  <description>Messages of uavcov's DDS bus (mission, terrain, clock, UAV state, team belief, target truth).</description>
  <maintainer email="uavcov@example.invalid">uavcov</maintainer>
  <license>Same as uavcov (the repository has no license file yet)</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
