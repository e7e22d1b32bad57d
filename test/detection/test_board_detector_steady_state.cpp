// A reused BoardDetector in steady state (issue 9): on a stream of frames like the
// nodes' it takes no page fault per call and allocates only what its output and
// OpenCV's filters need. This binary counts every heap allocation of the process
// (malloc and its siblings replaced by counting wrappers around glibc's).
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "support/detector_fixtures.h"
#include "oneshot_calib/detection/board_detector.h"
#include "oneshot_calib/simulation/scene_layout.h"

extern "C" {
void* __libc_malloc(size_t size);
void* __libc_calloc(size_t count, size_t size);
void* __libc_realloc(void* p, size_t size);
void* __libc_memalign(size_t alignment, size_t size);
}

namespace {
std::atomic<long> allocations{0};
}  // namespace

extern "C" {
void* malloc(size_t size) {
  ++allocations;
  return __libc_malloc(size);
}
void* calloc(size_t count, size_t size) {
  ++allocations;
  return __libc_calloc(count, size);
}
void* realloc(void* p, size_t size) {
  ++allocations;
  return __libc_realloc(p, size);
}
void* memalign(size_t alignment, size_t size) {
  ++allocations;
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(size_t alignment, size_t size) {
  ++allocations;
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** p, size_t alignment, size_t size) {
  ++allocations;
  *p = __libc_memalign(alignment, size);
  return *p != nullptr ? 0 : ENOMEM;
}
}

namespace oneshot_calib::core::test {
namespace {

/// Calls before the steady state: two passes over the frames, the kept buffers grown
/// to the largest frame's needs.
constexpr int kWarmUpCalls = 6;
constexpr int kMeasuredCalls = 6;
/// Windows of kMeasuredCalls measured at most, until one has no page fault.
constexpr int kMeasuredWindows = 3;
/// What a steady-state call still allocates on these frames (measured: 165 with one
/// thread, 221 with two): OpenCV's Gaussian and Sobel filters (about 50 per band of
/// rows, one band per thread), the edge pixels' setTo (one per band of stage 2: four per
/// thread with two threads or more), the corner candidates' search (its lists sized
/// once), the short-side corners' lists, the returned boards (three per board). The
/// helper threads are kept between calls. Before the buffers were kept it was about
/// 8,000 (a std::map per graph component, a vector per segment), before the candidates'
/// lists were sized once 261 and 263, then 149 and 199, and 165 and 215 before stage 2
/// ran in four bands per thread.
constexpr long kMaxAllocationsPerCall = 240;

long minorFaults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

/// The left views of three rendered KITTI-like scenes, as a node sees a looped bag.
std::vector<cv::Mat> frames() {
  std::vector<cv::Mat> images;
  for (const std::uint64_t seed : {1, 2, 3}) {
    LayoutOptions layout;
    layout.seed = seed;
    images.push_back(renderView(makeKittiLikeScene(layout), CameraId::kLeft, kittiRender(seed)));
  }
  return images;
}

class BoardDetectorSteadyState : public testing::TestWithParam<int> {};

TEST_P(BoardDetectorSteadyState, NoPageFaultAndFewAllocationsPerCallAfterTheWarmUp) {
  const std::vector<cv::Mat> images = frames();
  DetectorOptions options;
  options.detector_threads = GetParam();
  const BoardDetector detector(options);
  for (int k = 0; k < kWarmUpCalls; ++k) ASSERT_FALSE(detector.detect(images[k % images.size()]).empty());
  // The kernel itself may fault a page of a steady process now and then (page
  // migration, transparent huge page collapse, reclaim of a text page under load):
  // a window with faults is measured again, and the best window must have none. A
  // detector that faults on its own faults in every window.
  long fewest_faults = -1;
  long most_allocations_per_call = 0;
  size_t found = 0;
  for (int window = 0; window < kMeasuredWindows && fewest_faults != 0; ++window) {
    const long faults_before = minorFaults();
    const long allocations_before = allocations.load();
    for (int k = 0; k < kMeasuredCalls; ++k) found += detector.detect(images[k % images.size()]).size();
    const long allocations_per_call = (allocations.load() - allocations_before) / kMeasuredCalls;
    const long faults = minorFaults() - faults_before;
    std::printf("[ measured ] %d thread(s), window %d: %ld allocations per call, %ld page faults in %d calls\n",
                GetParam(), window + 1, allocations_per_call, faults, kMeasuredCalls);
    fewest_faults = fewest_faults < 0 ? faults : std::min(fewest_faults, faults);
    most_allocations_per_call = std::max(most_allocations_per_call, allocations_per_call);
  }
  EXPECT_GT(found, 0u);
  EXPECT_EQ(fewest_faults, 0) << "page faults in every window of " << kMeasuredCalls << " steady-state calls";
  EXPECT_LE(most_allocations_per_call, kMaxAllocationsPerCall);
}

INSTANTIATE_TEST_SUITE_P(Threads, BoardDetectorSteadyState, testing::Values(1, 2));

}  // namespace
}  // namespace oneshot_calib::core::test
