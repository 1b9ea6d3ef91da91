# Thermal models (docs/physics-models.md): unit tests of the pair formulas and the phase rule, and physics
# validation against exact solutions (conduction, Stefan, energy budget, Laplace, oscillation).
splat_gtest(splat_thermal_unit_tests LABEL unit SOURCES
  EnthalpyRuleTest.cpp
  PairFormulaTest.cpp
  SkinLedgerTest.cpp
)

splat_gtest(splat_thermal_physics_tests LABEL physics ENVIRONMENT OMP_WAIT_POLICY=PASSIVE SOURCES
  ConductionTest.cpp
  StefanTest.cpp
  ContactFreezingTest.cpp
  EnergyBudgetTest.cpp
  EjectaRuleTest.cpp
  QuiescentFreezeTest.cpp
)

# The extreme-scene matrix (issue 14, item 10): runs through the run loop of splat_app.
splat_gtest(splat_extreme_physics_tests LABEL physics ENVIRONMENT OMP_WAIT_POLICY=PASSIVE LIBS splat_app SOURCES
  ExtremeScenesTest.cpp
)

# Surface tension after calibration (uses the calibration procedure of splat_app).
splat_gtest(splat_surface_physics_tests LABEL physics ENVIRONMENT OMP_WAIT_POLICY=PASSIVE LIBS splat_app SOURCES
  SurfaceTensionTest.cpp
  SurfaceTension3DTest.cpp
)

# Continuum surface force with sigma as given (no calibration): Laplace and mode 2 (ContinuumSurfaceForce.h).
splat_gtest(splat_csf_physics_tests LABEL physics ENVIRONMENT OMP_WAIT_POLICY=PASSIVE LIBS splat_app SOURCES
  ContinuumSurfaceForceTest.cpp
)
