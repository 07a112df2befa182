#pragma once
// The shipped servicer, loaded once, for the gnc benchmarks (aborts when the
// URDF does not load: a benchmark without its model measures nothing).
#include <cstdlib>

#include "fsw/model/urdf_loader.hpp"

namespace syncarm::bench {

inline const model::RobotModel& servicer() {
  static const model::RobotModel m = [] {
    model::RobotModel r;
    if (!model::loadUrdfFile(SYNCARM_SOURCE_DIR "/sim/models/servicer.urdf", r).ok()) std::abort();
    return r;
  }();
  return m;
}

}  // namespace syncarm::bench
