# colcon reads ./colcon_defaults.yaml from the directory it runs in:
# `cd ros2_ws && colcon build` crawls the repository root for the packages.
build: {base-paths: [".."]}
test: {base-paths: [".."]}
list: {base-paths: [".."]}
graph: {base-paths: [".."]}
info: {base-paths: [".."]}
