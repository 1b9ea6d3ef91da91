#pragma once
// Small helpers for reading filter outputs in the tests.
#include <string>

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkTable.h"

namespace splat::testing {

inline double cell(vtkTable* t, const std::string& column, vtkIdType row = 0) {
  vtkDataArray* a = vtkDataArray::SafeDownCast(t->GetColumnByName(column.c_str()));
  if (!a) throw std::runtime_error("no column " + column);
  return a->GetTuple1(row);
}

inline double field(vtkFieldData* fd, const std::string& name) {
  vtkDataArray* a = fd->GetArray(name.c_str());
  if (!a) throw std::runtime_error("no field " + name);
  return a->GetTuple1(0);
}

}  // namespace splat::testing
