# The lattice-free medium (variant stokes_drag) at four points of mu_of_Iv's
# grid, for tools/compare against the lattice there:
#   tools/compare --tables docs/reproduction/mu_of_Iv/mu_of_Iv.csv \
#       docs/reproduction/media/media.csv --labels lattice,stokes_drag
# Compare the media in the mu(Iv), phi(Iv) and Z(Iv) planes too
# (tools/rheology on both tables), not only at equal phi and rate.
description: lattice against stokes_drag at four state points
scenario: ../base.yaml
variant: stokes_drag
threads: 1
set:
  modules.shape_clumps.packing.volume_fraction: [0.53, 0.56]
  domain.shear_rate: [10/s, 100/s]
fixed:
  modules.friction_luding.mu: 0.5
