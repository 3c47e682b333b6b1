# The framework: core (no physics law), fluid storage and kernels, I/O.
# One shared library, so that the host and every plugin see one module registry.
add_library(oobleck_framework SHARED
  bodies/Bodies.cpp
  bodies/Snapshots.cpp
  bodies/NeighbourList.cpp
  bodies/Packing.cpp
  bodies/RigidMotion.cpp
  bodies/Shape.cpp
  contacts/ContactStore.cpp
  contacts/Coordination.cpp
  contacts/ImplicitNetwork.cpp
  contacts/PairPipeline.cpp
  core/ConfigNode.cpp
  core/Dimension.cpp
  core/Domain.cpp
  core/Plugins.cpp
  core/Quantity.cpp
  core/Registry.cpp
  core/Run.cpp
  core/Scenario.cpp
  core/Scheduler.cpp
  core/Schema.cpp
  core/Simulation.cpp
  core/Timeseries.cpp
  core/BlockAverage.cpp
  core/StateArchive.cpp
  core/Units.cpp
  fluid/Boundaries.cpp
  fluid/Fields.cpp
  fluid/VelocitySamples.cpp
  fluid/Lattice.cpp
  fluid/SolidCoverage.cpp
  fluid/StoreChoice.cpp
  fluid/StreamCollide.cpp
  io/AtomicFile.cpp
  io/Hdf5File.cpp
  io/Json.cpp
  io/RunOutput.cpp
  io/Xdmf.cpp
)
target_include_directories(oobleck_framework PUBLIC ${PROJECT_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
target_link_libraries(oobleck_framework
  PUBLIC Eigen3::Eigen yaml-cpp oobleck_options
  PRIVATE spdlog::spdlog ${HDF5_C_LIBRARIES} ${CMAKE_DL_LIBS})
