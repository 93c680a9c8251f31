<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>rclpy_compat</name>
  <version>0.1.0</version>
  <description>Small rclpy-compatible runtime for machines without ROS 2: rosbags (Jazzy) messages as CDR, in-process bus or Eclipse Zenoh in rmw_zenoh's wire format.</description>
  <maintainer email="reentry-sil@users.noreply.github.com">reentry-sil developers</maintainer>
  <license>Apache-2.0</license>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <test_depend>python3-pytest</test_depend>
  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
