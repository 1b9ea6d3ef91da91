#pragma once
// Model presets: one case key (`model`) that sets a bundle of keys at once. A preset only fills in
// keys the case file (or --set) leaves out, so any of its choices can still be changed one by one.
//
// "as_published": the seed study's numerical model (docs/physics-models.md, "The study's model as
// published"): summation density (Eq. 1), cubic spline with h = dx, the symmetric momentum equation
// with the Eq. 3 stress, no shifting or density diffusion, the enthalpy rule (Eq. 13), and the study's
// 1 ns step, with three measured departures:
//  - the step: 1 ns at most (time.max_dt), shorter where the CFL limit asks (mean 0.78 ns at 45 deg):
//    the fixed 1 ns step (time.mode = "fixed", time.dt = 1e-9) blows up at the first contact, steps
//    113-168, for every c0 and perturbation tried, as the jet there outruns 0.25 h/dt - c0;
//  - heat: Cleary-Monaghan conduction with the real k, not Eqs. 7-11 (Eq. 7's q read as a
//    conductivity collapses the thermal step to 4e-18 s; at the fixed 1 ns step the internal
//    energy becomes non-finite at step 1000);
//  - surface tension: none, not Eqs. 4-5 (epsilon cannot be calibrated with the cubic spline at
//    h = dx, and at the 1 ns step the LJ force makes the impact unstable for every epsilon from 1e-9
//    to 6.75e-6 J/m tried);
// and c0 = 250 m/s, which the study does not give: the fastest sound speed for which 1 ns is within the
// CFL limit 0.25 h/(c0 + V) at dx = 1.5 um (1.14 ns).
#include <string>
#include <vector>

#include "case/CaseReader.h"

namespace splat {

/// The names `model` accepts ("custom": no preset).
const std::vector<std::string>& modelPresetNames();

/// The keys a preset sets, as --set would give them; empty for "custom" or an unknown name.
std::vector<KeyOverride> modelPresetKeys(const std::string& name);

}  // namespace splat
