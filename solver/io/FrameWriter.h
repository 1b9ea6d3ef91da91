#pragma once
// VTK XML PolyData output of solver frames: binary inline (base64), zlib-compressed, one vertex cell per
// particle; written whole or not at all (common/AtomicFile.h). The only VTK code of the solver.
#include <vtkSmartPointer.h>

#include <string>

#include "output/Frame.h"

class vtkPolyData;

namespace splat {

/// Converts a VTK-free frame to vtkPolyData (points, vertex cells, point and field data).
vtkSmartPointer<vtkPolyData> frameToPolyData(const Frame& frame);

/// Writes `frame` to `path` (.vtp) through `path.tmp` + rename; throws OutputError on failure.
void writeFrameVtp(const Frame& frame, const std::string& path);

}  // namespace splat
