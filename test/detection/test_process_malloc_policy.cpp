// The process malloc policy (detection/process_malloc_policy.h): freed buffers stay with
// the process, and a new thread allocates from the main arena. This binary is a process
// of its own; each test applies the policy (idempotent) before it measures.
#include <gtest/gtest.h>
#include <malloc.h>
#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include "oneshot_calib/detection/process_malloc_policy.h"

namespace oneshot_calib::core::test {
namespace {

/// An image-sized buffer: a 1392x512 float image [bytes].
constexpr size_t kBufferBytes = size_t{1392} * 512 * 4;

long minorFaults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

/// Page faults taken while allocating kBufferBytes, writing to every page and freeing it.
long faultsOfOneBuffer() {
  const long before = minorFaults();
  // Written through a volatile pointer: the compiler may not drop stores before free().
  volatile char* buffer = static_cast<volatile char*>(std::malloc(kBufferBytes));
  if (buffer == nullptr) return -1;
  for (size_t i = 0; i < kBufferBytes; i += 4096) buffer[i] = 1;
  std::free(const_cast<char*>(buffer));
  return minorFaults() - before;
}

/// The heaps (arenas) malloc_info reports.
int mallocArenas() {
  char* text = nullptr;
  size_t size = 0;
  FILE* out = open_memstream(&text, &size);
  if (out == nullptr) return -1;
  malloc_info(0, out);
  std::fclose(out);
  int heaps = 0;
  for (const char* p = text; (p = std::strstr(p, "<heap nr=")) != nullptr; ++p) ++heaps;
  std::free(text);
  return heaps;
}

TEST(ProcessMallocPolicy, IsAccepted) { EXPECT_TRUE(applyProcessMallocPolicy()); }

TEST(ProcessMallocPolicy, AFreedImageBufferIsReusedWithoutPageFaults) {
  ASSERT_TRUE(applyProcessMallocPolicy());
  EXPECT_GT(faultsOfOneBuffer(), 100);  // the heap grows once: fresh pages
  // With glibc's defaults the first buffer is a mapping of its own, unmapped when freed,
  // and the second comes from fresh heap pages (the threshold adapts): 696 faults.
  for (int k = 0; k < 3; ++k) EXPECT_LT(faultsOfOneBuffer(), 10) << "allocation " << k + 2;
}

TEST(ProcessMallocPolicy, ANewThreadAllocatesFromTheMainArena) {
  ASSERT_TRUE(applyProcessMallocPolicy());
  const int before = mallocArenas();
  ASSERT_GE(before, 1);
  std::thread helper([] {
    void* volatile p = std::malloc(1000);
    std::free(p);
  });
  helper.join();
  // With glibc's defaults the helper's first allocation creates an arena (a new heap).
  EXPECT_EQ(mallocArenas(), before);
  EXPECT_EQ(mallocArenas(), kMallocArenas);
}

}  // namespace
}  // namespace oneshot_calib::core::test
