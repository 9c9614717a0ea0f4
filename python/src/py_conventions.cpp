// KUKA's conventions: X, Y, Z (mm), A, B, C (deg) of a frame, and the Turn and Status of a configuration.
#include "bindings.hpp"

#include <kuka_kdl/conventions/kuka_pose.hpp>
#include <kuka_kdl/conventions/status_turn.hpp>

#include <algorithm>

namespace kuka_kdl::python {

namespace {

using namespace pybind11::literals;

py::array_t<double> toXyzAbc(py::handle t) {
  bool batch = false;
  const std::vector<KDL::Frame> frames = toFrames(t, "to_kuka_xyzabc: T", &batch);
  const auto n = static_cast<py::ssize_t>(frames.size());
  py::array_t<double> out = batch ? newDoubles({n, 6}) : newDoubles({6});
  double* o = out.mutable_data();
  for (py::ssize_t i = 0; i < n; ++i) {
    const conventions::KukaXyzAbc p = conventions::toKukaXyzAbc(frames[static_cast<std::size_t>(i)]);
    const double v[6] = {p.x, p.y, p.z, p.a, p.b, p.c};
    std::copy(v, v + 6, o + 6 * i);
  }
  return out;
}

py::array_t<double> fromXyzAbc(py::handle xyzabc) {
  bool batch = false;
  const DoubleArray rows = toJointRows(xyzabc, 6, "from_kuka_xyzabc: xyzabc", &batch, "numbers X, Y, Z, A, B, C");
  const py::ssize_t n = batch ? rows.shape(0) : 1;
  py::array_t<double> out = batch ? newDoubles({n, 4, 4}) : newDoubles({4, 4});
  for (py::ssize_t i = 0; i < n; ++i) {
    const double* r = rows.data() + 6 * i;
    writeMatrix(conventions::fromKukaXyzAbc({r[0], r[1], r[2], r[3], r[4], r[5]}), out.mutable_data() + 16 * i);
  }
  return out;
}

py::object turn(py::handle q) {
  bool batch = false;
  const DoubleArray rows = toJointRows(q, 6, "kuka_turn: q", &batch);
  if (!batch) return py::int_(conventions::kukaTurn(rows.data()));
  py::array_t<std::uint8_t> out(rows.shape(0));
  for (py::ssize_t i = 0; i < rows.shape(0); ++i) out.mutable_data()[i] = conventions::kukaTurn(rows.data() + 6 * i);
  return std::move(out);
}

// "B010" for 2 with 3 bits: KRL's binary literal, most significant bit first.
std::string bits(unsigned value, int count) {
  std::string s = "B";
  for (int i = count - 1; i >= 0; --i) s += (value >> i) & 1U ? '1' : '0';
  return s;
}

}  // namespace

void bindConventions(py::module_& m) {
  m.def("to_kuka_xyzabc", &toXyzAbc, "T"_a,
        "KUKA's X, Y, Z (mm) and A, B, C (deg; R = Rz(A) Ry(B) Rx(C)) of a 4x4 frame (m): shape (6,); a stack "
        "(N, 4, 4) gives (N, 6). A and C in (-180, 180], B in [-90, 90]; at B = +-90 A is 0.");
  m.def("from_kuka_xyzabc", &fromXyzAbc, "xyzabc"_a,
        "The 4x4 frame (m) of KUKA's X, Y, Z (mm), A, B, C (deg): (6,) -> (4, 4); (N, 6) -> (N, 4, 4).");
  m.def("kuka_turn", &turn, "q"_a,
        "KUKA Turn T of 6 axis values (rad): bit i set when axis A(i+1) is negative. (N, 6) gives (N,) uint8.");
  m.def("kuka_status", &conventions::kukaStatus, "overhead"_a, "a3_at_or_above_stretched"_a, "a5_negative"_a,
        "KUKA Status S from its three conditions (bit 0 wrist centre at negative x in the A1 frame, bit 1 A3 at "
        "or above its stretched angle, bit 2 A5 negative). IkSolver.status_turn(q) computes them for a chain.");
  m.def(
      "status_turn_text",
      [](py::handle status, py::handle turn) {
        return "S '" + bits(intArgument<unsigned>(status, "status_turn_text: status", 0, 7), 3) + "' T '" +
               bits(intArgument<unsigned>(turn, "status_turn_text: turn", 0, 63), 6) + "'";
      },
      "status"_a, "turn"_a, "KRL's spelling of a Status and Turn, e.g. \"S 'B010' T 'B000010'\".");
}

}  // namespace kuka_kdl::python
