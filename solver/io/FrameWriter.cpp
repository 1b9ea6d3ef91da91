#include "FrameWriter.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkXMLPolyDataWriter.h>

#include "common/AtomicFile.h"
#include "common/Error.h"

namespace splat {
namespace {

vtkSmartPointer<vtkDataArray> toVtkArray(const NamedArray& a) {
  vtkSmartPointer<vtkDataArray> out;
  switch (a.type) {
    case ArrayType::Float64:
      out = vtkSmartPointer<vtkDoubleArray>::New();
      break;
    case ArrayType::Int32:
      out = vtkSmartPointer<vtkTypeInt32Array>::New();
      break;
    case ArrayType::Int64:
      out = vtkSmartPointer<vtkTypeInt64Array>::New();
      break;
  }
  out->SetName(a.name.c_str());
  out->SetNumberOfComponents(a.components);
  out->SetNumberOfTuples(static_cast<vtkIdType>(a.tuples()));
  for (std::size_t i = 0; i < a.values.size(); ++i)
    out->SetVariantValue(static_cast<vtkIdType>(i), a.values[i]);
  return out;
}

}  // namespace

vtkSmartPointer<vtkPolyData> frameToPolyData(const Frame& frame) {
  const vtkIdType n = static_cast<vtkIdType>(frame.size());
  auto coords = vtkSmartPointer<vtkDoubleArray>::New();
  coords->SetNumberOfComponents(3);
  coords->SetNumberOfTuples(n);
  std::copy(frame.points.begin(), frame.points.end(), coords->GetPointer(0));
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coords);

  // One vertex cell per particle, built directly as offsets + connectivity.
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  auto conn = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->SetNumberOfValues(n + 1);
  conn->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i) {
    offsets->SetValue(i, i);
    conn->SetValue(i, i);
  }
  offsets->SetValue(n, n);
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  verts->SetData(offsets, conn);

  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetVerts(verts);
  for (const auto& a : frame.point_data) {
    if (static_cast<vtkIdType>(a.tuples()) != n)
      throw OutputError("frame array '" + a.name + "' has " + std::to_string(a.tuples()) + " tuples for " +
                        std::to_string(n) + " points");
    pd->GetPointData()->AddArray(toVtkArray(a));
  }
  if (auto* v = pd->GetPointData()->GetArray("Velocity")) pd->GetPointData()->SetVectors(v);
  for (const auto& a : frame.field_data) pd->GetFieldData()->AddArray(toVtkArray(a));
  return pd;
}

void writeFrameVtp(const Frame& frame, const std::string& path) {
  auto pd = frameToPolyData(frame);
  auto w = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  // The writer fills a string and writeFileAtomically puts it on disk: VTK's own file output reports
  // success on a full disk and leaves a truncated file (issue 14, item 5).
  w->WriteToOutputStringOn();
  w->SetInputData(pd);
  // Binary (base64, zlib-compressed) inline, not appended: with expat >= 2.5.0-1+deb12u2 (Debian 12
  // security updates: "reparse deferral", CVE-2023-52425) VTK 9.2's reader fails on appended data,
  // raw or base64 ("not well-formed (invalid token)"), so appended frames do not open in
  // ParaView 5.11 on an up-to-date Debian 12. VTK fixed its parser in 9.3.
  w->SetDataModeToBinary();
  w->SetCompressorTypeToZLib();
  w->SetHeaderTypeToUInt64();
  if (w->Write() != 1) throw OutputError("cannot encode frame " + path);
  writeFileAtomically(path, w->GetOutputString());
}

}  // namespace splat
