#include "fault_injection.h"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>

#include "command_line.h"
#include "oneshot_calib/io/option_schema.h"

namespace oneshot_calib::tools {
namespace {

/// The variable's integer value, -1 if unset; throws UsageError below min_value.
int environmentInteger(const char* name, int min_value) {
  const char* text = std::getenv(name);
  if (text == nullptr) return -1;
  int value = 0;
  if (!core::parseOptionText(text, &value) || value < min_value) {
    throw UsageError(std::string("environment ") + name + " needs an integer >= " + std::to_string(min_value) +
                     ", not '" + text + "'");
  }
  return value;
}

}  // namespace

core::CalibrationWriteHook calibrationWriteHookFromEnvironment() {
  const int fault_after = environmentInteger("ONESHOT_CALIB_FAULT_AFTER_FILES", 1);
  const int delay_ms = environmentInteger("ONESHOT_CALIB_WRITE_DELAY_MS", 0);
  if (fault_after < 0 && delay_ms < 0) return {};
  return [fault_after, delay_ms](int entries) {
    if (entries == fault_after) kill(getpid(), SIGKILL);
    if (delay_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  };
}

}  // namespace oneshot_calib::tools
