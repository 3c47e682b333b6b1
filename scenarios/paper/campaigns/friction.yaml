# mu(Iv), mu - mu_1 and phi_J(mu_m), Z_J(mu_m) over the microscopic friction
# (Results, Figs. 2 to 5): mu_m = 0.01, 0.1, 1, 10 (0.5 is mu_of_Iv's) at
# three volume fractions and two shear rates. The medium is the lattice
# until media.yaml's comparison says the cheaper one may stand in.
description: mu(Iv) and phi_J, Z_J over mu_m, lattice
scenario: ../base.yaml
variant: lattice
threads: 1
set:
  modules.friction_luding.mu: [0.01, 0.1, 1, 10]
  modules.shape_clumps.packing.volume_fraction: [0.50, 0.54, 0.58]
  domain.shear_rate: [10/s, 100/s]
