# The framework in layers, each a shared library that links only the layers
# below it (and is linked with --no-undefined, so a call into a higher layer
# fails to link):
#   core      configuration, units, registry, plugins, checkpoints (no physics law)
#   io        HDF5, JSON and XDMF writers
#   bodies    rigid bodies, neighbour lists, packing
#   fluid     lattice storage and kernels
#   contacts  pair laws' interfaces, contact store, implicit network
#   sim       what assembles a run: Simulation, Scheduler, Run, PairPipeline, RunOutput
# check_layers.cmake refuses an include from a higher layer at every build.
# The registry lives in oobleck_core, so the host and every plugin see one.
function(oobleck_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;LAYERS;PRIVATE" ${ARGN})
  add_library(oobleck_${name} SHARED ${L_SOURCES})
  target_include_directories(oobleck_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/oobleck>)
  set_target_properties(oobleck_${name} PROPERTIES EXPORT_NAME ${name})
  target_link_libraries(oobleck_${name} PUBLIC oobleck_options ${L_LAYERS} PRIVATE ${L_PRIVATE})
  # (Clang links a sanitizer's runtime into executables only: there its
  # shared libraries leave the runtime's symbols to the executable.)
  if(NOT (OOBLECK_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang"))
    target_link_options(oobleck_${name} PRIVATE -Wl,--no-undefined)
  endif()
  add_dependencies(oobleck_${name} oobleck_layering)
endfunction()

add_custom_target(oobleck_layering
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake
  COMMENT "Checking the framework's layering")

oobleck_layer(core
  SOURCES
    core/AtomicFile.cpp core/BlockAverage.cpp core/BoundaryType.cpp core/ConfigNode.cpp core/Dimension.cpp core/Domain.cpp core/Memory.cpp
    core/Plugins.cpp core/Progress.cpp core/Quantity.cpp core/Registry.cpp core/Scenario.cpp core/Schema.cpp
    core/StateArchive.cpp core/Timeseries.cpp core/Units.cpp
  LAYERS Eigen3::Eigen yaml-cpp
  PRIVATE ${CMAKE_DL_LIBS})
oobleck_layer(io
  SOURCES io/Hdf5File.cpp io/Json.cpp io/Xdmf.cpp
  LAYERS oobleck_core
  PRIVATE ${HDF5_C_LIBRARIES})
target_include_directories(oobleck_io PUBLIC ${HDF5_INCLUDE_DIRS})
oobleck_layer(bodies
  SOURCES bodies/Bodies.cpp bodies/NeighbourList.cpp bodies/Packing.cpp bodies/RigidMotion.cpp bodies/Shape.cpp
          bodies/Snapshots.cpp
  LAYERS oobleck_core)
oobleck_layer(fluid
  SOURCES fluid/Fields.cpp fluid/HaloFill.cpp fluid/HaloRule.cpp fluid/Lattice.cpp fluid/SolidCoverage.cpp fluid/StoreChoice.cpp
          fluid/StreamCollide.cpp fluid/VelocitySamples.cpp
  LAYERS oobleck_core)
oobleck_layer(contacts
  SOURCES contacts/ContactStore.cpp contacts/Coordination.cpp contacts/ImplicitNetwork.cpp
  LAYERS oobleck_bodies)
oobleck_layer(sim
  SOURCES sim/PairPipeline.cpp sim/PressureControl.cpp sim/Run.cpp sim/RunOutput.cpp sim/Scheduler.cpp sim/ShearControl.cpp sim/Simulation.cpp
          sim/SuspensionStress.cpp
  LAYERS oobleck_io oobleck_contacts oobleck_fluid)

# What modules, plugins, the bench and the tests link; an installed oobleck
# exports it as oobleck::framework (cmake/Install.cmake).
add_library(oobleck_framework INTERFACE)
target_link_libraries(oobleck_framework INTERFACE oobleck_sim)
set_target_properties(oobleck_framework PROPERTIES EXPORT_NAME framework)
add_library(oobleck::framework ALIAS oobleck_framework)
