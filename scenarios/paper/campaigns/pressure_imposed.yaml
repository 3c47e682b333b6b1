# phi(Iv) and mu(Iv) at an imposed particle pressure (issue "imposed shear
# stress and imposed pressure"), the lattice-free medium of the paper's
# system at mu_m = 0.5 and 30 /s: four pressures span Iv = eta_f rate / P
# from 1e-3 to 1.5e-2, and phi is the output. Beside it,
# volume_imposed_lattice_free.yaml runs the same medium at imposed phi.
# A box of 48 x 32 x 48 um (about 150 spheres) to strain 5, a few minutes
# per run on one core: the comparison of the two ensembles, not the paper's
# box.
#   tools/sweep --campaign scenarios/paper/campaigns/pressure_imposed.yaml --commit
#   tools/rheology docs/reproduction/volume_imposed_lattice_free/volume_imposed_lattice_free.csv \
#       --pressure-imposed docs/reproduction/pressure_imposed/pressure_imposed.csv
description: phi(Iv), mu(Iv) at imposed P, lattice-free, 48 x 32 x 48 box
scenario: ../pressure_imposed.yaml
variant: stokes_drag
threads: 1
set:
  domain.pressure: [2 Pa, 5 Pa, 12 Pa, 30 Pa]
fixed:
  domain.cells: [48, 32, 48]
