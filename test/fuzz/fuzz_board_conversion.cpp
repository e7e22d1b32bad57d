// The Board message conversion (src/ros/board_conversions.cpp, fromMsg): a message with
// any id, rows, cols, corners and covariances, as a node's callback receives it. Built
// when the generated message headers exist (after a catkin build, build_ws/devel/include).
#include <fuzzer/FuzzedDataProvider.h>

#include <cstdint>
#include <cstdlib>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/ros/board_conversions.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzedDataProvider input(data, size);
  oneshot_calib::Board msg;
  msg.id = input.ConsumeIntegral<uint32_t>();
  // Small grids mostly, any value sometimes (the product must not overflow).
  msg.rows = input.ConsumeBool() ? input.ConsumeIntegralInRange<uint32_t>(0, 16) : input.ConsumeIntegral<uint32_t>();
  msg.cols = input.ConsumeBool() ? input.ConsumeIntegralInRange<uint32_t>(0, 16) : input.ConsumeIntegral<uint32_t>();
  msg.corners.resize(input.ConsumeIntegralInRange<size_t>(0, 300));
  for (auto& corner : msg.corners) {
    corner.x = input.ConsumeFloatingPoint<double>();
    corner.y = input.ConsumeFloatingPoint<double>();
  }
  msg.covariances.resize(input.ConsumeIntegralInRange<size_t>(0, 900));
  for (double& value : msg.covariances) value = input.ConsumeFloatingPoint<double>();
  try {
    const oneshot_calib::core::Board board = oneshot_calib::fromMsg(msg);
    if (board.corners_px.size() != static_cast<size_t>(board.rows) * static_cast<size_t>(board.cols)) std::abort();
  } catch (const oneshot_calib::core::InvalidInputError&) {
  }
  return 0;
}
