// libFuzzer target: any bytes as the files of `kuka-kdl view --weld DIR` or `--trajectory DIR` must give
// a path or a ViewInputError naming the file, never a crash, a sanitizer error (UBSan's float -> int
// conversions included), a leak or another exception. The input is: one byte choosing the reader
// (even: weld, odd: trajectory), then summary.json, a NUL byte, then the CSV (no NUL: all of it is
// summary.json and the CSV is empty). Built by -DKUKA_KDL_FUZZ=ON with clang++; run by
// `bash tools/dev.sh fuzz`.
#include <kuka_kdl/view/cell_view.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool weld = (data[0] & 1) == 0;
  const std::string rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  const std::size_t nul = rest.find('\0');
  const std::string summary = rest.substr(0, nul);
  const std::string csv = nul == std::string::npos ? std::string() : rest.substr(nul + 1);
  try {
    const kuka_kdl::view::PathView path = weld ? kuka_kdl::view::weldPathFromFiles(summary, csv, "fuzz")
                                               : kuka_kdl::view::trajectoryPathFromFiles(summary, csv, "fuzz");
    if (path.samples.empty()) std::abort();  // the readers promise at least one sample
  } catch (const kuka_kdl::view::ViewInputError& e) {
    if (e.where().rfind("fuzz/", 0) != 0) std::abort();  // every message names the file
  }
  return 0;
}
