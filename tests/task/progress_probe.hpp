// A progress callback for the tests of the long calls (validation, trajectory study, weld job): it
// records its calls, checks that done never decreases, that the total never changes and done <= total,
// and can throw at its first call with done >= a threshold (as Python's Ctrl-C handler does), to check
// that the long call stops there.
#pragma once

#include <gtest/gtest.h>

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <cstdint>
#include <string>
#include <vector>

namespace kuka_kdl::test {

struct ProgressStop : std::runtime_error {
  ProgressStop() : std::runtime_error("stopped by the progress callback") {}
};

class ProgressProbe {
 public:
  /// \p throw_from: the first call with done >= it throws ProgressStop; SIZE_MAX: none.
  explicit ProgressProbe(std::size_t throw_from = SIZE_MAX) : throw_from_(throw_from) {}

  std::function<void(std::size_t, std::size_t)> callback() {
    return [this](std::size_t done, std::size_t total) {
      if (calls_ > 0 && (done < done_ || total != total_))
        problem_ = "went back: " + state() + " -> " + pair(done, total);
      if (done > total && problem_.empty()) problem_ = "done > total: " + pair(done, total);
      if (thrown_ && problem_.empty()) problem_ = "called again after it threw";
      done_ = done;
      total_ = total;
      ++calls_;
      dones_.push_back(done);
      if (done >= throw_from_) {
        thrown_ = true;
        throw ProgressStop();
      }
    };
  }
  std::size_t calls() const { return calls_; }
  std::size_t done() const { return done_; }
  std::size_t total() const { return total_; }
  /// done of every call, in order.
  const std::vector<std::size_t>& dones() const { return dones_; }
  /// Empty when every call was consistent with the ones before.
  const std::string& problem() const { return problem_; }
  std::string state() const { return pair(done_, total_); }

 private:
  static std::string pair(std::size_t d, std::size_t t) { return std::to_string(d) + "/" + std::to_string(t); }
  std::size_t throw_from_;
  bool thrown_ = false;
  std::size_t calls_ = 0, done_ = 0, total_ = 0;
  std::vector<std::size_t> dones_;
  std::string problem_;
};

/// \p run(callback) runs the long call with that progress callback. Once through: consistent calls, at
/// least \p min_calls of them, the last with done == total > 0. Then stopped at its first call, half-way
/// and at its last call but one (each in another stage of a call with several): ProgressStop comes out,
/// and no call comes after the one that threw.
template <class Run>
void expectProgressAndStop(const Run& run, std::size_t min_calls) {
  ProgressProbe full;
  run(full.callback());
  EXPECT_TRUE(full.problem().empty()) << full.problem();
  EXPECT_GE(full.calls(), min_calls);
  EXPECT_GT(full.total(), 0u);
  EXPECT_EQ(full.done(), full.total());
  ASSERT_GE(full.calls(), 2u);
  const std::vector<std::size_t>& d = full.dones();
  for (const std::size_t from : {d.front(), full.total() / 2, d[d.size() - 2]}) {
    SCOPED_TRACE("stopped at done >= " + std::to_string(from) + " of " + std::to_string(full.total()));
    ProgressProbe stop(from);
    EXPECT_THROW(run(stop.callback()), ProgressStop);
    EXPECT_GE(stop.done(), from);
    EXPECT_TRUE(stop.problem().empty()) << stop.problem();  // among others: no call after the throw
  }
}

}  // namespace kuka_kdl::test
