// Pieces for the batch tests (matches/batch/batch.h, batch_ranks.h): piece i's record is a known
// function of i alone (with doubles that must travel bit for bit), and pieces differ in length, as
// corner episodes and games do.
#pragma once

#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

namespace mslsim::testing {

inline nlohmann::json toy_record(std::int64_t i) {
  const double x = static_cast<double>(i);
  return {{"piece", i},
          {"root", std::sqrt(x + 0.5)},
          {"third", 1.0 / (x + 3.0)},
          {"label", "piece " + std::to_string(i)},
          {"odd", i % 2 == 1}};
}

// 0 to 1.6 ms, varying from piece to piece.
inline std::chrono::microseconds toy_duration(std::int64_t i) {
  return std::chrono::microseconds((i * 7 % 5) * 400);
}

inline nlohmann::json play_toy(std::int64_t i) {
  std::this_thread::sleep_for(toy_duration(i));
  return toy_record(i);
}

}  // namespace mslsim::testing
