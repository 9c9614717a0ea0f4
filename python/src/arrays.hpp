// numpy <-> KDL for the bindings: shapes checked with messages that name the argument, C-contiguous
// float64 input used in place (anything else converted once), output arrays allocated by numpy.
#pragma once

#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <string>
#include <vector>

namespace kuka_kdl::python {

namespace py = pybind11;

/// A C-contiguous float64 array (what every binding reads).
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// \p obj as a C-contiguous float64 array: the same object when it already is one, else one converted copy.
/// \throws py::type_error naming \p what when \p obj is not numeric (a string, None, an object array).
DoubleArray toDoubleArray(py::handle obj, const std::string& what);

/// "(4, 4)", "(N, 6)": the shape of \p a as Python prints it.
std::string shapeText(const py::array& a);

/// Whether \p a's data is not at its dtype's alignment: numpy's ALIGNED flag, and the pointer itself
/// (numpy keeps the flag set when `.data` is assigned a buffer at an odd address).
bool misaligned(const py::array& a);

/// The frames of \p obj: one (4, 4) matrix or a stack (N, 4, 4), row-major homogeneous (the last row
/// is not read). \p batch is set to whether a stack was given.
/// \throws py::value_error naming \p what for any other shape.
std::vector<KDL::Frame> toFrames(py::handle obj, const std::string& what, bool* batch);
/// \p obj checked to be (4, 4) or (N, 4, 4), as an array (for stacks converted chunk by chunk).
DoubleArray toMatrixArray(py::handle obj, const std::string& what, bool* batch);
/// Matrices \p offset ... \p offset + \p n - 1 of \p a (from toMatrixArray) as frames into \p out; no Python call.
void framesOf(const DoubleArray& a, std::size_t offset, std::size_t n, KDL::Frame* out) noexcept;
/// One (4, 4) matrix.
KDL::Frame toFrame(py::handle obj, const std::string& what);

/// \p f written row-major as a 4×4 homogeneous matrix into \p out (16 doubles).
inline void writeMatrix(const KDL::Frame& f, double* out) noexcept {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out[4 * i + j] = f.M(i, j);
    out[4 * i + 3] = f.p(i);
  }
  out[12] = out[13] = out[14] = 0;
  out[15] = 1;
}
/// A new (4, 4) array of \p f.
py::array_t<double> matrixArray(const KDL::Frame& f);

/// A new float64 array of \p shape, uninitialised.
py::array_t<double> newDoubles(const std::vector<py::ssize_t>& shape);

/// Joint values: a (\p dof,) vector (any 1-D sequence of numbers).
/// \throws py::value_error naming \p what when the length is not \p dof.
KDL::JntArray toJoints(py::handle obj, unsigned dof, const std::string& what);
/// A (n,) array of \p q.
py::array_t<double> jointsArray(const KDL::JntArray& q);

/// Rows of \p dof joint values: (dof,) (one row, \p batch false) or (N, dof).
/// \throws py::value_error naming \p what and \p values (what a row holds) for another shape.
DoubleArray toJointRows(py::handle obj, unsigned dof, const std::string& what, bool* batch,
                        const std::string& values = "joint values");

}  // namespace kuka_kdl::python
