# A friction plugin built out of tree against an installed oobleck, as a
# researcher's own repository would (plugins/README.md): PLUGIN_ROOT holds
# plugins/rolling_friction's files and nothing of oobleck's but the install.
cmake_minimum_required(VERSION 3.20)
project(out_of_tree_plugin LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(oobleck REQUIRED)
add_library(my_rolling_friction MODULE ${PLUGIN_ROOT}/plugins/rolling_friction/RollingFriction.cpp)
target_include_directories(my_rolling_friction PRIVATE ${PLUGIN_ROOT})
target_link_libraries(my_rolling_friction PRIVATE oobleck::framework)
set_target_properties(my_rolling_friction PROPERTIES PREFIX "")
