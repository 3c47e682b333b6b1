# Built-in boundary types, a folder each: the geometry (BoundaryType) and the
# fluid's halo rule, registered under one name. An OBJECT library, like the
# modules, so the self-registering statics cannot be dropped.
add_library(oobleck_boundaries OBJECT
  lees_edwards/LeesEdwards.cpp
  periodic/Periodic.cpp
  walls/Walls.cpp
)
target_link_libraries(oobleck_boundaries PUBLIC oobleck_framework oobleck_options)
