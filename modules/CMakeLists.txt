# Built-in physics modules. An OBJECT library: every object file is linked
# into each executable, so the self-registering statics cannot be dropped.
add_library(oobleck_modules OBJECT
  compression/Compression.cpp
  coupling_nt/CouplingNT.cpp
  coupling_nt/SolidFraction.cpp
  coupling_stokes_drag/CouplingStokesDrag.cpp
  critical_load/CriticalLoad.cpp
  friction_luding/FrictionLuding.cpp
  fluid_lbm/FluidLBM.cpp
  fluid_lbm/InitialFlow.cpp
  lubrication/Lubrication.cpp
  observers/BodyTotals.cpp
  observers/ContactNetwork.cpp
  observers/DragProbe.cpp
  observers/FluidTotals.cpp
  observers/Observers.cpp
  observers/PairResistance.cpp
  observers/ShearRate.cpp
  observers/StressObserver.cpp
  repulsion/Repulsion.cpp
  shape_clumps/BodyFile.cpp
  shape_clumps/ClumpGenerator.cpp
  shape_clumps/MassProperties.cpp
  shape_clumps/ShapeClumps.cpp
  shape_clumps/SizeDistribution.cpp
)
target_link_libraries(oobleck_modules PUBLIC oobleck_framework oobleck_options)
