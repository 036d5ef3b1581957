// fieldstar Python module: numpy arrays as grids and cost maps.
#include "arrays.hpp"

#include "fieldstar/io/read_error.hpp"
#include "fieldstar/run.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

namespace fieldstar::python {

namespace {

std::string shapeText(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

/// Calls f(x, y, value) for every element of a (height, width) array of T, through its strides.
template <class T, class F>
void forEachCell(const ArrayView& v, F&& f) {
  const auto* base = static_cast<const char*>(v.array.data());
  const py::ssize_t rowStride = v.array.strides(0), columnStride = v.array.strides(1);
  for (int y = 0; y < v.height; ++y)
    for (int x = 0; x < v.width; ++x) {
      T value;
      std::memcpy(&value, base + y * rowStride + x * columnStride, sizeof value);
      f(x, y, value);
    }
}

/// forEachCell for the element type of the view, the value passed as double (integers up to 2^53
/// exactly; only zero / nonzero and costs <= 256 matter).
template <class F>
void forEachValue(const ArrayView& v, F&& f) {
  auto as = [&](auto tag) { forEachCell<decltype(tag)>(v, [&](int x, int y, auto value) { f(x, y, double(value)); }); };
  switch (v.kind == 'f' ? -v.itemsize : v.kind == 'u' ? 100 + v.itemsize : v.itemsize) {
    case -4: return as(float{});
    case -8: return as(double{});
    case 1: return as(std::int8_t{});
    case 2: return as(std::int16_t{});
    case 4: return as(std::int32_t{});
    case 8: return as(std::int64_t{});
    case 101: return as(std::uint8_t{});
    case 102: return as(std::uint16_t{});
    case 104: return as(std::uint32_t{});
    case 108: return as(std::uint64_t{});
    default: throw std::logic_error("fieldstar: unexpected array item size");  // viewArray converts the others
  }
}

}  // namespace

ArrayView viewArray(py::handle value, const char* what, bool costs) {
  const py::module_ np = py::module_::import("numpy");
  py::array a = np.attr("asarray")(value);
  const std::string name = what;
  if (a.ndim() != 2) throw run::InputError(name + ": expected a 2-D array of shape (height, width), got shape " + shapeText(a));
  const py::dtype dtype = a.dtype();
  const char kind = dtype.kind();
  const bool ok = costs ? (kind == 'f' || kind == 'i' || kind == 'u') : (kind == 'b' || kind == 'i' || kind == 'u');
  if (!ok)
    throw run::InputError(name + ": dtype " + std::string(py::str(static_cast<const py::handle&>(dtype))) + " is not " +
                          (costs ? "a real number type (float or integer)" : "bool or integer (nonzero = wall)"));
  const io::ReadLimits limits;  // the readers' limits: per side and cells
  if (a.shape(0) == 0 || a.shape(1) == 0) throw run::InputError(name + ": shape " + shapeText(a) + " has no cells");
  if (a.shape(0) > limits.maxDimension || a.shape(1) > limits.maxDimension || a.shape(0) * a.shape(1) > limits.maxCells)
    throw run::InputError(name + ": shape " + shapeText(a) + " exceeds the limit of " + std::to_string(limits.maxDimension) +
                          " cells a side and " + std::to_string(limits.maxCells) + " cells");
  // Native byte order, and item sizes forEachValue reads (float16 and long double become float64).
  const bool odd = kind == 'f' && dtype.itemsize() != 4 && dtype.itemsize() != 8;
  if (odd) a = a.attr("astype")(np.attr("float64"));
  else if (!dtype.attr("isnative").cast<bool>()) a = a.attr("astype")(dtype.attr("newbyteorder")("="));
  ArrayView v;
  v.kind = kind == 'b' ? 'u' : char(a.dtype().kind());
  v.itemsize = a.dtype().itemsize();
  v.height = int(a.shape(0));
  v.width = int(a.shape(1));
  v.array = std::move(a);
  return v;
}

OccupancyGrid gridFrom(const ArrayView& v) {
  OccupancyGrid grid(v.width, v.height);
  forEachValue(v, [&](int x, int y, double value) {
    if (value != 0.0) grid.setBlocked(x, y);
  });
  return grid;
}

CostMap costsFrom(const ArrayView& v) {
  CostMap costs(v.width, v.height);
  forEachValue(v, [&](int x, int y, double value) {
    const std::size_t i = costs.index(x, y);
    if (value == 0.0 || value == HUGE_VAL) {
      costs.setWall(i);
    } else if (value >= CostMap::kMinCost && value <= CostMap::kMaxCost) {
      costs.setCost(i, value);
    } else {
      char text[200];
      std::snprintf(text, sizeof text, "costs: cell (%d,%d) (row %d, column %d) is %g; a cost is 1 to %g (0 or inf: a wall)", x,
                    y, y, x, value, CostMap::kMaxCost);
      throw run::InputError(text);
    }
  });
  return costs;
}

void requireSameShape(const ArrayView& costs, int width, int height) {
  if (costs.width != width || costs.height != height)
    throw run::InputError("costs: shape (" + std::to_string(costs.height) + ", " + std::to_string(costs.width) +
                          ") differs from the grid's (" + std::to_string(height) + ", " + std::to_string(width) + ")");
}

}  // namespace fieldstar::python
