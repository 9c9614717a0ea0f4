/// \file
/// \brief The project's one exception family for bad input files (kuka_kdl::core). Only the loaders of
///        input files throw it (model::RobotModel::fromFile/fromString, task::parseProgram/loadProgram,
///        task::parseKrlDat, mass::SolidModel::fromFile/fromString), with the first problem found and where
///        it is; everything else reports through codes, a Result or a validation::Report (core/result.hpp).
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace kuka_kdl::core {

class InputError : public std::runtime_error {
 public:
  /// \p where: the file and the element, line or field ("kr6.urdf: joint 'A2'"), may be empty.
  InputError(const std::string& what, std::string where) : std::runtime_error(what), where_(std::move(where)) {}
  const std::string& where() const noexcept { return where_; }

 private:
  std::string where_;
};

}  // namespace kuka_kdl::core
