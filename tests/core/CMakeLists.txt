# Tests of the physics core: unit (kernels, neighbour search, scenes) and physics (validation).
splat_gtest(splat_core_tests LABEL unit SOURCES
  KernelTest.cpp
  NeighbourSearchTest.cpp
  SceneTest.cpp
  InstabilityTest.cpp
  CanonicalOrderTest.cpp
  MomentumTermTest.cpp
  FluidSampleTest.cpp
  ParticleShiftingTest.cpp
  ConnectedClustersTest.cpp
  ImpactMetricsTest.cpp
)
target_compile_definitions(splat_core_tests PRIVATE SPLAT_SOURCE_DIR="${SPLAT_SOURCE_DIR}")

# One thread (so no thread waits at a barrier): the validation scenes are small (0.7k-4k particles),
# so with two threads on a shared 2-core machine (or under ctest -j) barriers dominate: the dam break
# took 94 s instead of 10 s. The threaded paths are exercised by the unit tests (default threads).
splat_gtest(splat_physics_tests LABEL physics ENVIRONMENT OMP_NUM_THREADS=1 SOURCES
  DamBreakTest.cpp
  ShearFlowTest.cpp
  HydrostaticTest.cpp
  ConservationTest.cpp
  ImpactWallTest.cpp
  CavitationTest.cpp
  EllipticalDropTest.cpp
  SlidingFilmTest.cpp
  ImpactVofTest.cpp
)

# Checkpoint state (issue 14, item 9): a restored simulation continues bit for bit. Default threads:
# the continuation must match with the same thread count, threaded reductions included.
splat_gtest(splat_restart_physics_tests LABEL physics ENVIRONMENT OMP_WAIT_POLICY=PASSIVE SOURCES
  RestartStateTest.cpp
)
