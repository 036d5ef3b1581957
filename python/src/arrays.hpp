// fieldstar Python module: numpy arrays as the core's grids and cost maps. Any layout (C or Fortran
// order, strided slices, non-native byte order) is read through its strides.
#pragma once

#include "fieldstar/costs.hpp"
#include "fieldstar/grid.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace fieldstar::python {

namespace py = pybind11;

/// A 2-D array checked and held for reading without the GIL (the holder keeps it alive).
struct ArrayView {
  py::array array;  ///< native byte order
  char kind = 0;    ///< numpy's dtype kind: 'b', 'i', 'u', 'f'
  py::ssize_t itemsize = 0;
  int height = 0;
  int width = 0;
};

/// `value` (an array or anything numpy.asarray takes) as a (height, width) array of bool or
/// integers (`costs` = false) or of real numbers (`costs` = true). Throws InputError naming
/// `what`, the shape or the dtype. Needs the GIL.
ArrayView viewArray(py::handle value, const char* what, bool costs);

/// The occupancy grid of a view (nonzero = wall). Needs no GIL.
OccupancyGrid gridFrom(const ArrayView& view);
/// The terrain costs of a view: 1 to CostMap::kMaxCost per cell, 0 or inf a wall; anything else
/// is an InputError naming the cell and the value. Needs no GIL.
CostMap costsFrom(const ArrayView& view);
/// Throws InputError unless the costs have the grid's shape.
void requireSameShape(const ArrayView& costs, int width, int height);

}  // namespace fieldstar::python
