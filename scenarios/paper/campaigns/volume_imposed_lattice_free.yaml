# The volume-imposed counterpart of pressure_imposed.yaml: the lattice-free
# medium of the paper's system (base.yaml, variant stokes_drag) at mu_m =
# 0.5 and 30 /s in the same 48 x 32 x 48 um box to strain 5, at four volume
# fractions across the range the imposed pressures reach. At phi = 0.58 the
# medium is past its frictional jamming at this rate: that run's stress
# grew until a pair overlapped at strain 3.3 (sigma_tilde about 300 at
# phi = 0.57 already), so the grid stops at 0.57.
#   tools/sweep --campaign scenarios/paper/campaigns/volume_imposed_lattice_free.yaml --commit
description: phi(Iv), mu(Iv) at imposed phi, lattice-free, 48 x 32 x 48 box
scenario: ../base.yaml
variant: stokes_drag
threads: 1
set:
  modules.shape_clumps.packing.volume_fraction: [0.52, 0.55, 0.56, 0.57]
fixed:
  domain.shear_rate: 30/s
  domain.cells: [48, 32, 48]
