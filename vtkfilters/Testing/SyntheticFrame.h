#pragma once
// A SplatSPH frame (docs/output-format.md) built from a synthetic particle set, with every
// contract array and field-data entry, optionally with a layer of substrate particles.
#include <string>

#include "SyntheticParticles.h"
#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTypeInt64Array.h"

namespace splat::testing {

inline void addField(vtkFieldData* fd, const char* name, std::initializer_list<double> values) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(static_cast<int>(values.size()));
  a->SetNumberOfTuples(1);
  int k = 0;
  for (double v : values) a->SetComponent(0, k++, v);
  fd->AddArray(a);
}

/// The frame of `s`; `substrateLayer` adds a layer of Kind 1 particles under the droplet's
/// bounding box at z = -dx/2 (they must be ignored by every filter). `keep(i)` selects the
/// droplet particles to include (for splitting across ranks).
template <typename Keep>
vtkSmartPointer<vtkPolyData> makeFrame(const metrics::FrameDroplets& s, bool substrateLayer, Keep keep) {
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  auto vel = vtkSmartPointer<vtkDoubleArray>::New();
  vel->SetName("Velocity");
  vel->SetNumberOfComponents(3);
  auto scalar = [](const char* name) {
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    a->SetName(name);
    return a;
  };
  auto density = scalar("Density"), pressure = scalar("Pressure"), mass = scalar("Mass"),
       temperature = scalar("Temperature"), energy = scalar("InternalEnergy"), lf = scalar("LiquidFraction");
  auto phase = vtkSmartPointer<vtkIntArray>::New();
  phase->SetName("Phase");
  auto kind = vtkSmartPointer<vtkIntArray>::New();
  kind->SetName("Kind");
  auto id = vtkSmartPointer<vtkTypeInt64Array>::New();
  id->SetName("Id");
  auto ejected = vtkSmartPointer<vtkIntArray>::New();  // the enthalpy phase model's array
  ejected->SetName("Ejected");
  auto add = [&](const double* x, double m, double rho, double f, int ph, int k, long long ident,
                 int ej = 0) {
    pts->InsertNextPoint(x);
    const double v[3] = {0.0, 0.0, 0.0};
    vel->InsertNextTuple(v);
    density->InsertNextValue(rho);
    pressure->InsertNextValue(0.0);
    mass->InsertNextValue(m);
    temperature->InsertNextValue(3000.0);
    energy->InsertNextValue(1e6);
    lf->InsertNextValue(f);
    phase->InsertNextValue(ph);
    kind->InsertNextValue(k);
    id->InsertNextValue(ident);
    ejected->InsertNextValue(ej);
  };
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (int c = 0; c < 2; ++c) {
      lo[c] = std::min(lo[c], s.point(i)[c]);
      hi[c] = std::max(hi[c], s.point(i)[c]);
    }
    if (keep(i))
      add(s.point(i), s.mass[i], s.density[i], s.liquidFraction[i], s.phase[i], 0, static_cast<long long>(i),
          i < s.ejected.size() ? s.ejected[i] : 0);
  }
  if (substrateLayer) {
    const double dx = s.info.spacing;
    long long ident = static_cast<long long>(s.size());
    for (double x = lo[0] - 2 * dx; x <= hi[0] + 2 * dx; x += dx)
      for (double y = (s.info.dimension == 2 ? 0.0 : lo[1] - 2 * dx);
           y <= (s.info.dimension == 2 ? 0.0 : hi[1] + 2 * dx); y += dx) {
        const double p[3] = {x, y, -0.5 * dx};
        if (keep(static_cast<std::size_t>(ident)))
          add(p, s.mass.empty() ? 1.0 : s.mass[0], kRho, 0.0, 0, 1, ident);
        ++ident;
      }
  }
  auto frame = vtkSmartPointer<vtkPolyData>::New();
  frame->SetPoints(pts);
  vtkNew<vtkCellArray> verts;
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i) verts->InsertNextCell(1, &i);
  frame->SetVerts(verts);
  for (vtkDataArray* a : std::initializer_list<vtkDataArray*>{vel, density, pressure, mass, temperature,
                                                              energy, lf, phase, kind, id, ejected})
    frame->GetPointData()->AddArray(a);
  vtkFieldData* fd = frame->GetFieldData();
  const metrics::FrameInfo& f = s.info;
  addField(fd, "TimeValue", {f.time});
  addField(fd, "Step", {static_cast<double>(f.step)});
  addField(fd, "Dimension", {static_cast<double>(f.dimension)});
  addField(fd, "ParticleSpacing", {f.spacing});
  addField(fd, "SmoothingLength", {f.smoothingLength});
  addField(fd, "DropletDiameter", {f.dropletDiameter});
  addField(fd, "ImpactAngle", {f.impactAngleDeg});
  addField(fd, "ImpactSpeed", {100.0});
  addField(fd, "MeltingTemperature", {2950.0});
  addField(fd, "SubstrateOrigin", {f.substrateOrigin[0], f.substrateOrigin[1], f.substrateOrigin[2]});
  addField(fd, "SubstrateNormal", {f.substrateNormal[0], f.substrateNormal[1], f.substrateNormal[2]});
  return frame;
}

inline vtkSmartPointer<vtkPolyData> makeFrame(const metrics::FrameDroplets& s, bool substrateLayer = true) {
  return makeFrame(s, substrateLayer, [](std::size_t) { return true; });
}

}  // namespace splat::testing
