// The heightmap grid's point counts as HDF5 attributes `grid_nx`, `grid_ny` of one object: the
// one place the dataset and the EDS model file write and read them.
#pragma once

#include <H5Cpp.h>

#include <string>

#include "envs/heightmap/grid_shape.h"

namespace hmloco {

void WriteGridShape(H5::H5Object& object, const GridShape& grid);
// Throws std::runtime_error naming `source` when an attribute is missing.
GridShape ReadGridShape(const H5::H5Object& object, const std::string& source);

}  // namespace hmloco
