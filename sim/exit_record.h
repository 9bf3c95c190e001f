// ExitRecord: a particle that left the silo through the outlet, and when (simulated seconds since
// the opening). Its own header so that plain-data users (app/frame.h) need not include the engine.
#pragma once
#include <cstdint>

namespace silo::sim {

struct ExitRecord {
  std::int32_t tag;
  double time_s;
};

}  // namespace silo::sim
