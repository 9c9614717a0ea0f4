#include "arrays.hpp"

#include <kuka_kdl/ik/batch.hpp>

#include <cstdint>
#include <cstring>
#include <sstream>

namespace kuka_kdl::python {

namespace {

[[noreturn]] void notNumbers(py::handle obj, const std::string& what, const std::string& found) {
  throw py::type_error(what + ": expected an array of numbers, got " +
                       (found.empty() ? std::string(py::str(obj.get_type().attr("__name__"))) : found));
}

// The dtype kinds that are not real numbers: text, bytes, complex, objects, records, dates.
bool realKind(char kind) {
  return kind == 'f' || kind == 'i' || kind == 'u' || kind == 'b';
}

}  // namespace

DoubleArray toDoubleArray(py::handle obj, const std::string& what) {
  if (obj.is_none() || py::isinstance<py::str>(obj) || py::isinstance<py::bytes>(obj)) notNumbers(obj, what, "");
  // numpy's cast would parse strings and drop imaginary parts: look at what numpy makes of the input first.
  const py::array given =
      py::isinstance<py::array>(obj) ? py::reinterpret_borrow<py::array>(obj) : py::array::ensure(obj);
  if (!given) {  // (ensure gives a null handle, with the error cleared, for what numpy cannot convert)
    PyErr_Clear();
    notNumbers(obj, what, "");
  }
  const char kind = given.dtype().kind();
  if (!realKind(kind)) notNumbers(obj, what, "an array of dtype " + std::string(py::str(given.dtype())));
  DoubleArray a = DoubleArray::ensure(given);
  if (!a) {
    PyErr_Clear();
    notNumbers(obj, what, "");
  }
  // A C-contiguous float64 view at an odd address is read in place by ensure(): copy it to aligned memory.
  if (misaligned(a)) {
    DoubleArray aligned(std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()));
    std::memcpy(aligned.mutable_data(), static_cast<const void*>(a.data()), static_cast<std::size_t>(a.nbytes()));
    return aligned;
  }
  return a;
}

bool misaligned(const py::array& a) {
  const auto alignment = a.dtype().attr("alignment").cast<std::uintptr_t>();
  return !(a.flags() & py::detail::npy_api::NPY_ARRAY_ALIGNED_) ||
         reinterpret_cast<std::uintptr_t>(a.data()) % alignment != 0;
}

std::string shapeText(const py::array& a) {
  std::ostringstream s;
  s << "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s << (i ? ", " : "") << a.shape(i);
  s << (a.ndim() == 1 ? ",)" : ")");
  return s.str();
}

DoubleArray toMatrixArray(py::handle obj, const std::string& what, bool* batch) {
  DoubleArray a = toDoubleArray(obj, what);
  const bool one = a.ndim() == 2 && a.shape(0) == 4 && a.shape(1) == 4;
  const bool many = a.ndim() == 3 && a.shape(1) == 4 && a.shape(2) == 4;
  if (!one && !many)
    throw py::value_error(what + ": expected a 4x4 homogeneous matrix (4, 4) or a stack of them (N, 4, 4), got shape " +
                          shapeText(a));
  *batch = many;
  return a;
}

void framesOf(const DoubleArray& a, std::size_t offset, std::size_t n, KDL::Frame* out) noexcept {
  const double* d = a.data() + 16 * offset;
  for (std::size_t i = 0; i < n; ++i) out[i] = ik::frameFromRows(d + 16 * i);
}

std::vector<KDL::Frame> toFrames(py::handle obj, const std::string& what, bool* batch) {
  const DoubleArray a = toMatrixArray(obj, what, batch);
  std::vector<KDL::Frame> frames(*batch ? static_cast<std::size_t>(a.shape(0)) : 1);
  framesOf(a, 0, frames.size(), frames.data());
  return frames;
}

KDL::Frame toFrame(py::handle obj, const std::string& what) {
  bool batch = false;
  std::vector<KDL::Frame> f = toFrames(obj, what, &batch);
  if (batch) throw py::value_error(what + ": expected one 4x4 matrix, got a stack of " + std::to_string(f.size()));
  return f[0];
}

py::array_t<double> newDoubles(const std::vector<py::ssize_t>& shape) {
  return py::array_t<double>(shape);
}

py::array_t<double> matrixArray(const KDL::Frame& f) {
  py::array_t<double> m({4, 4});
  writeMatrix(f, m.mutable_data());
  return m;
}

KDL::JntArray toJoints(py::handle obj, unsigned dof, const std::string& what) {
  const DoubleArray a = toDoubleArray(obj, what);
  if (a.ndim() != 1 || a.shape(0) != static_cast<py::ssize_t>(dof))
    throw py::value_error(what + ": expected " + std::to_string(dof) + " joint values, shape (" + std::to_string(dof) +
                          ",), got shape " + shapeText(a));
  KDL::JntArray q(dof);
  for (unsigned i = 0; i < dof; ++i) q(i) = a.data()[i];
  return q;
}

py::array_t<double> jointsArray(const KDL::JntArray& q) {
  py::array_t<double> a(static_cast<py::ssize_t>(q.rows()));
  for (unsigned i = 0; i < q.rows(); ++i) a.mutable_data()[i] = q(i);
  return a;
}

DoubleArray toJointRows(py::handle obj, unsigned dof, const std::string& what, bool* batch, const std::string& values) {
  DoubleArray a = toDoubleArray(obj, what);
  const auto n = static_cast<py::ssize_t>(dof);
  if (a.ndim() == 1 && a.shape(0) == n) {
    *batch = false;
  } else if (a.ndim() == 2 && a.shape(1) == n) {
    *batch = true;
  } else {
    throw py::value_error(what + ": expected " + std::to_string(dof) + " " + values + " (" + std::to_string(dof) +
                          ",) or rows of them (N, " + std::to_string(dof) + "), got shape " + shapeText(a));
  }
  return a;
}

}  // namespace kuka_kdl::python
