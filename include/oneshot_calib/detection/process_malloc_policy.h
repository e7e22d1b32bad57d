#pragma once
/// The malloc settings of a process that runs the detector, set once at its start
/// (before any thread) by the nodes (ros/node_main.h) and the tools that detect
/// (detect_boards, calibrate, benchmark_detector); docs/detector.md, "Speed and memory".
///
/// glibc's defaults cost such a process page faults on every frame and on its first
/// detection: buffers above 128 kB get a mapping of their own, unmapped when freed (the
/// threshold then adapts, and freed memory at the top of the heap is trimmed), so an
/// image-sized buffer freed and allocated again comes back as fresh pages; and a thread's
/// first allocation creates a malloc arena of its own (a new heap: fresh pages), which the
/// detector's helper thread does on the first call (about 250 page faults on a KITTI frame).
namespace oneshot_calib::core {

/// Allocations up to this size come from the heap, not from a mapping of their own [bytes]
/// (glibc's largest: 32 MB on 64-bit; a 1392x512 float image is 2.9 MB).
constexpr int kMallocMmapThresholdBytes = 32 << 20;
/// Free memory at the top of the heap is given back to the kernel only beyond this [bytes]:
/// more than a frame's worth of buffers, so a steady stream of frames reuses its pages.
constexpr int kMallocTrimThresholdBytes = 256 << 20;
/// One arena: every thread allocates from the main heap, which already holds the memory
/// the process freed (the image decoder's, the last frame's). The detector's threads
/// allocate little once their buffers exist, so they hardly contend for it.
constexpr int kMallocArenas = 1;

/// Sets the three (mallopt; fixed thresholds also switch off glibc's adjusting of them).
/// True if glibc accepted every setting.
bool applyProcessMallocPolicy();

}  // namespace oneshot_calib::core
