#pragma once
// The type a per-particle array is exported as. Values are stored as double; the frame writer
// converts them to this type (particles/FieldRegistry.h, output/Frame.h).
namespace splat {

enum class ArrayType { Float64, Int32, Int64 };

}  // namespace splat
