#include "perception/grid_shape_io.h"

#include "policy/nn/hdf5_attributes.h"

namespace hmloco {

void WriteGridShape(H5::H5Object& object, const GridShape& grid) {
  WriteIntAttribute(object, "grid_nx", grid.nx);
  WriteIntAttribute(object, "grid_ny", grid.ny);
}

GridShape ReadGridShape(const H5::H5Object& object, const std::string& source) {
  GridShape g;
  g.nx = static_cast<int>(ReadIntAttribute(object, "grid_nx", source));
  g.ny = static_cast<int>(ReadIntAttribute(object, "grid_ny", source));
  return g;  // the readers check the counts against what they need
}

}  // namespace hmloco
