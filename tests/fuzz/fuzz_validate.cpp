// libFuzzer target: any bytes through the validator's entry point must give a report (and its JSON),
// never a crash, a sanitizer error, a leak or an exception; and the loader, which shares the
// validator's structure checker and parse (model/urdf_parse.hpp), refuses exactly what the validator
// could not load. Built by -DKUKA_KDL_FUZZ=ON with clang++;
// run by `bash tools/dev.sh fuzz` with tests/data/urdf_broken and urdf/ as the seed corpus.
#include <kuka_kdl/model/robot_model.hpp>
#include <kuka_kdl/validation/validate.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  kuka_kdl::validation::Options options;
  options.states = 3;  // exercise the sampled checks, briefly: the fuzzer is after the parsing paths
  const kuka_kdl::validation::Report report = kuka_kdl::validation::validateString(xml, "fuzz", options);
  const std::string json = report.toJson();
  bool loads = true;
  try {
    (void)kuka_kdl::model::RobotModel::fromString(xml, "fuzz");
  } catch (const kuka_kdl::model::ModelError&) {
    loads = false;
  }
  if (loads != report.loaded) std::abort();  // the loader and the validator disagree
  return json.empty() ? -1 : 0;              // (never empty) keeps the serialisation from being optimised away
}
