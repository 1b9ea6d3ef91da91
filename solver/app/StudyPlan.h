#pragma once
// `splatsph study`: one scene over a matrix of numerical choices. The runs are the baseline (the case as
// it is), a resolution ladder (one key, usually numerics.spacing, over several values) and one-at-a-time
// variations (each value of each --vary axis changes that key alone). A run whose resolved case equals
// an earlier one's (a ladder rung at the case's own spacing, a variation to the value the case has) is
// not run twice: it refers to the earlier run's folder. VTK-free; cli/StudyCommand.cpp runs the plan
// through the sweep runner and StudyAnalysis.h measures it.
#include <string>
#include <vector>

#include "SweepPlan.h"

namespace splat {

struct StudyPlan {
  GridAxis ladder;  ///< key empty: no ladder
  /// Each value is one run; "v&key2=v2&..." also sets the keys the choice needs with it (summation
  /// density: "summation&numerics.density_diffusion=0"), the run named by v alone.
  std::vector<GridAxis> variations;
  /// Each value is one run changed by far less than any case could mean (the impact speed x (1 +- 1e-6)):
  /// how far such runs spread from the baseline is the noise floor a choice's change must exceed.
  GridAxis noise;  ///< key empty: none
};

struct StudyRun {
  SweepRun run;       ///< folder name, overrides (index: position in the study)
  std::string axis;   ///< "baseline", "ladder", "noise" or the varied key
  std::string value;  ///< the value of the ladder or the varied key ("" for the baseline)
  long same_as = -1;  ///< >= 0: its resolved case is that run's; it is not run itself
};

/// The default ladder of the matrix: 2D dx = 3, 1.5, 0.75, 0.375 um; 3D dx = 3, 2, 1.5 um.
GridAxis defaultLadder(int dimension);

/// The baseline, then the ladder coarse to fine as given, the variations in order, the noise runs.
/// Throws CaseError when the ladder's or the noise's key is also varied or a key is varied twice.
std::vector<StudyRun> planStudy(const StudyPlan& plan);

/// Marks each run whose resolved case (resolved[i], the TOML text) equals an earlier run's as the same as
/// that run (same_as); the runs to start are those with same_as < 0.
void mergeIdenticalRuns(std::vector<StudyRun>& runs, const std::vector<std::string>& resolved);

/// The folder a run's results are in: its own, or the one of the run it is the same as.
const std::string& studyRunFolder(const std::vector<StudyRun>& runs, std::size_t i);

}  // namespace splat

namespace splat {

/// The numbers of a case the default variations are relative to.
struct StudyBaseline {
  double smoothing_ratio = 1.0;
  double sound_speed = 0.0;  ///< the c0 the run will have (10 x the impact speed when the case leaves 0)
  double cfl = 0.25;
};

/// The matrix around a case: every kernel, h/dx x 0.75 and x 1.25, c0 x 0.5 and x 2, the CFL
/// coefficient x 0.5 and x 2, both density formulations, both viscosities, heat off. Values equal to
/// the case's own are planned too and merged into the baseline by mergeIdenticalRuns.
std::vector<GridAxis> defaultVariations(const StudyBaseline& b);

/// The default noise runs: droplet.speed x (1 + 1e-6) and x (1 - 1e-6), a change no measurement could
/// resolve; no axis (empty key) without an impact speed.
GridAxis defaultNoise(double impact_speed);

}  // namespace splat
