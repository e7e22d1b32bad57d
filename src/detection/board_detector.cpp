#include "oneshot_calib/detection/board_detector.h"

#include <algorithm>
#include <cstdlib>
#include <new>
#include <utility>

#include <sys/mman.h>
#include <sys/resource.h>
#include <chrono>
#include <mutex>
#include <thread>

#include "oneshot_calib/detection/corner_graph.h"
#include "oneshot_calib/detection/corner_refiner.h"
#include "oneshot_calib/detection/detector_thread_pool.h"
#include "oneshot_calib/detection/edge_pixels.h"
#include "oneshot_calib/detection/edge_segments.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/detection/grid_assembler.h"
#include "oneshot_calib/detection/grid_completer.h"
#include "oneshot_calib/detection/grid_consistency.h"
#include "oneshot_calib/detection/image_gradients.h"
#include "oneshot_calib/detection/junction_model_refiner.h"

namespace oneshot_calib::core {

namespace {

/// One block of memory for the full-size images of one image size, aligned to and
/// advised for transparent huge pages: a first call then takes one page fault per
/// 2 MB instead of one per 4 kB (where the kernel has no huge pages, as many as before).
class ImageBlock {
 public:
  ImageBlock() = default;
  ImageBlock(const ImageBlock&) = delete;
  ImageBlock& operator=(const ImageBlock&) = delete;
  ~ImageBlock() { std::free(data_); }
  /// Points each of `images` at its own part of the block, sized `size` with 4-byte
  /// pixels of the given types; reallocates only when the size changes.
  void assign(const cv::Size& size, const std::vector<std::pair<cv::Mat*, int>>& images) {
    constexpr size_t kHugePage = size_t{2} << 20;
    const size_t image_bytes = static_cast<size_t>(size.area()) * 4;
    const size_t bytes = (image_bytes * images.size() + kHugePage - 1) / kHugePage * kHugePage;
    if (size != size_ || bytes != bytes_) {
      std::free(data_);
      data_ = static_cast<unsigned char*>(std::aligned_alloc(kHugePage, bytes));
      if (data_ == nullptr) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
      madvise(data_, bytes, MADV_HUGEPAGE);
#endif
      size_ = size;
      bytes_ = bytes;
    }
    for (size_t k = 0; k < images.size(); ++k)
      *images[k].first = cv::Mat(size, images[k].second, data_ + k * image_bytes);
  }

 private:
  unsigned char* data_ = nullptr;
  size_t bytes_ = 0;
  cv::Size size_;
};

}  // namespace

struct DetectorWorkspace {
  std::mutex in_use;
  DetectorThreadPool pool;  ///< helper threads of every stage, kept between calls
  ImageBlock block;  ///< holds the images of gradients and edges.index
  ImageGradients gradients;
  EdgePixels edges;
  std::vector<std::vector<EdgePixel>> edge_bands;  ///< band k > 0's edge pixels (band 0 writes edges.pixels)
  std::vector<size_t> band_offsets;                 ///< where band k's edge pixels go in edges.pixels
  EdgeSegmentBuffers segment_buffers;
  std::vector<EdgeSegment> segments;
  std::vector<CornerRefiner::Workspace> refiners;  ///< one per thread
  std::vector<RefinedCorner> refined;              ///< per candidate
  std::vector<char> dropped;                       ///< per candidate, written by the threads
  std::vector<bool> dropped_flags;                 ///< the same for linkCornerCandidates
  GridAssemblerBuffers grid_buffers;
  std::vector<CornerGrid> grids;
  GridCompleterBuffers completer_buffers;
  std::vector<std::pair<int, int>> junction_jobs;  ///< (board, corner) of stage 7
  std::vector<JunctionFit> junction_fits;          ///< per job, written by the threads
  std::vector<char> junction_fitted;               ///< per job
};

BoardDetector::BoardDetector(const DetectorOptions& options)
    : options_(options), workspace_(std::make_shared<DetectorWorkspace>()) {
  if (options.min_rows < 2 || options.min_cols < 2) throw InvalidInputError("min_rows and min_cols must be at least 2");
  if (options.gaussian_sigma_px <= 0.0) throw InvalidInputError("gaussian_sigma_px must be positive");
  if (options.ransac_iterations < 1) throw InvalidInputError("ransac_iterations must be at least 1");
  if (options.detector_threads < 0) throw InvalidInputError("detector_threads must be 0 (one per core) or positive");
}

namespace {

/// Where a stage began: the clock and the process's page faults.
struct StageStart {
  std::chrono::steady_clock::time_point time = std::chrono::steady_clock::now();
  long faults = pageFaults();

  static long pageFaults() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_minflt + usage.ru_majflt;
  }
  /// Milliseconds and page faults since the start into *ms, *faults; the next stage starts now.
  void lap(double* ms, long* stage_faults) {
    const StageStart now;
    *ms = std::chrono::duration<double, std::milli>(now.time - time).count();
    *stage_faults = now.faults - faults;
    *this = now;
  }
};

/// The share of an image's pixels its edge pixels' lists are sized for at first: a KITTI
/// frame has 0.067 (47,398 of 712,704 on the garage frame).
constexpr double kEdgePixelShare = 0.125;
/// Stage 2's bands of rows per thread (with more than one thread).
constexpr int kEdgeBandsPerThread = 4;

int threadCount(int requested, size_t jobs) {
  const int cores = std::max(1u, std::thread::hardware_concurrency());
  const int wanted = requested > 0 ? requested : cores;
  return static_cast<int>(std::min<size_t>(static_cast<size_t>(wanted), std::max<size_t>(jobs, 1)));
}

}  // namespace

void BoardDetector::refineJunctions(const cv::Mat& grey, std::vector<Board>* boards, DetectorWorkspace* ws) const {
  if (options_.junction_model.junction_max_square_px <= 0.0) return;
  // Every corner of every board is one job; each reads only its board's corners as they
  // came from stage 6, so the result does not depend on the threads.
  ws->junction_jobs.clear();
  for (size_t b = 0; b < boards->size(); ++b)
    for (size_t i = 0; i < (*boards)[b].corners_px.size(); ++i)
      ws->junction_jobs.emplace_back(static_cast<int>(b), static_cast<int>(i));
  const size_t jobs = ws->junction_jobs.size();
  ws->junction_fits.resize(jobs);
  ws->junction_fitted.assign(jobs, 0);
  const JunctionModelRefiner refiner(grey, options_.junction_model);
  std::atomic<size_t> next{0};
  ws->pool.run(threadCount(options_.detector_threads, jobs), [&](int) {
    for (size_t j = next++; j < jobs; j = next++) {
      const auto [b, i] = ws->junction_jobs[j];
      ws->junction_fitted[j] = refiner.refineCorner((*boards)[static_cast<size_t>(b)], i, &ws->junction_fits[j]);
    }
  });
  for (size_t j = 0; j < jobs; ++j) {
    if (!ws->junction_fitted[j]) continue;
    Board& board = (*boards)[static_cast<size_t>(ws->junction_jobs[j].first)];
    const size_t i = static_cast<size_t>(ws->junction_jobs[j].second);
    board.corners_px[i] = ws->junction_fits[j].position_px;
    board.covariances_px2[i] = ws->junction_fits[j].covariance_px2;
  }
}

std::vector<Board> BoardDetector::detect(const cv::Mat& grey, DetectorTimings* timings) const {
  DetectorTimings local;
  DetectorTimings& t = timings != nullptr ? *timings : local;
  StageStart stage;
  std::unique_lock<std::mutex> kept(workspace_->in_use, std::try_to_lock);
  DetectorWorkspace own;
  DetectorWorkspace& ws = kept.owns_lock() ? *workspace_ : own;
  checkGreyImage(grey);
  ws.block.assign(grey.size(), {{&ws.gradients.smoothed, CV_32FC1},
                                {&ws.gradients.gx, CV_32FC1},
                                {&ws.gradients.gy, CV_32FC1},
                                {&ws.gradients.magnitude, CV_32FC1},
                                {&ws.edges.index, CV_32SC1}});
  // Stages 1 and 2 in horizontal bands of rows, one per worker thread; each step reads
  // the previous step's rows around its band, so the threads meet between steps.
  const int workers = threadCount(options_.detector_threads, static_cast<size_t>(grey.rows));
  const auto band = [&](int k) { return cv::Range(grey.rows * k / workers, grey.rows * (k + 1) / workers); };
  const ImageGradients& gradients = ws.gradients;
  for (const GradientStep step : {GradientStep::Convert, GradientStep::Smooth, GradientStep::Differentiate})
    ws.pool.run(workers, [&](int k) { computeImageGradientRows(grey, options_.gaussian_sigma_px, step, band(k), &ws.gradients); });
  stage.lap(&t.gradients_ms, &t.gradients_faults);
  // Stage 2 in more bands than threads, each thread taking the next band in turn: the
  // bands' edge pixels differ in number (the boards are not spread evenly over the rows).
  const EdgePixels& edges = ws.edges;
  const int edge_bands = workers == 1 ? 1 : std::min(grey.rows, kEdgeBandsPerThread * workers);
  const auto edge_band = [&](size_t b) {
    return cv::Range(grey.rows * static_cast<int>(b) / edge_bands, grey.rows * static_cast<int>(b + 1) / edge_bands);
  };
  ws.edge_bands.resize(static_cast<size_t>(edge_bands));
  const auto band_pixels = [&](size_t b) { return b == 0 ? &ws.edges.pixels : &ws.edge_bands[b]; };
  // Each list sized once for kEdgePixelShare of its pixels, so that a first call's lists
  // do not move to fresh memory each time they grow (only the pages written are touched).
  ws.edges.pixels.reserve(static_cast<size_t>(grey.total() * kEdgePixelShare));
  for (size_t b = 1; b < ws.edge_bands.size(); ++b)
    ws.edge_bands[b].reserve(static_cast<size_t>(edge_band(b).size() * grey.cols * kEdgePixelShare));
  ws.pool.runEach(workers, ws.edge_bands.size(), [&](size_t b, int) {
    extractEdgePixelRows(gradients, options_.min_gradient, edge_band(b), band_pixels(b), &ws.edges.index);
  });
  ws.band_offsets.resize(ws.edge_bands.size());
  size_t edge_count = 0;
  for (size_t b = 0; b < ws.edge_bands.size(); ++b) {
    ws.band_offsets[b] = edge_count;
    edge_count += band_pixels(b)->size();
  }
  ws.edges.pixels.resize(edge_count);
  ws.pool.runEach(workers, ws.edge_bands.size() - 1, [&](size_t b, int) {
    placeEdgePixelRows(ws.edge_bands[b + 1], ws.band_offsets[b + 1], &ws.edges);
  });
  stage.lap(&t.edge_pixels_ms, &t.edge_pixels_faults);
  groupEdgeSegments(edges, options_.min_segment_length_px, &ws.segment_buffers, &ws.segments, &ws.pool, workers);
  const std::vector<EdgeSegment>& segments = ws.segments;
  stage.lap(&t.segments_ms, &t.segments_faults);
  std::vector<CornerCandidate> candidates = findCornerCandidates(segments, options_, &ws.pool, workers);
  stage.lap(&t.candidates_ms, &t.candidates_faults);

  // Each candidate refines on its own: the threads take the next one in turn and the
  // result does not depend on which thread refined it.
  const CornerRefiner refiner(gradients, edges, segments, options_);
  std::vector<RefinedCorner>& refined = ws.refined;
  std::vector<char>& dropped = ws.dropped;
  refined.resize(candidates.size());
  dropped.assign(candidates.size(), 0);
  const int threads = threadCount(options_.detector_threads, candidates.size());
  if (ws.refiners.size() < static_cast<size_t>(threads)) ws.refiners.resize(threads);
  ws.pool.runEach(threads, candidates.size(), [&](size_t i, int k) {
    dropped[i] = !refiner.refine(candidates[i], &refined[i], &ws.refiners[k]);
  });
  stage.lap(&t.refine_ms, &t.refine_faults);
  ws.dropped_flags.assign(dropped.begin(), dropped.end());
  linkCornerCandidates(&candidates, ws.dropped_flags, segments.size());

  assembleGrids(candidates, options_.min_rows, options_.min_cols, &ws.grid_buffers, &ws.grids);
  if (options_.complete_grids)
    GridCompleter(gradients.smoothed, segments, refiner, options_)
        .complete(&candidates, &refined, &dropped, &ws.grids, &ws.refiners[0], &ws.completer_buffers);
  std::vector<Board> boards;
  boards.reserve(ws.grids.size());
  for (const CornerGrid& grid : ws.grids) {
    Board board;
    board.rows = grid.rows;
    board.cols = grid.cols;
    board.corners_px.reserve(grid.corners.size());
    board.covariances_px2.reserve(grid.corners.size());
    for (int index : grid.corners) {
      board.corners_px.push_back(refined[index].position_px);
      board.covariances_px2.push_back(refined[index].covariance_px2);
    }
    boards.push_back(std::move(board));
  }
  refineJunctions(grey, &boards, &ws);
  if (options_.repair_grid_outliers)
    for (Board& board : boards) repairGridOutliers(&board, options_.grid_consistency);
  std::sort(boards.begin(), boards.end(), [](const Board& a, const Board& b) { return a.centroid().x < b.centroid().x; });
  for (size_t i = 0; i < boards.size(); ++i) boards[i].id = static_cast<int>(i);
  stage.lap(&t.boards_ms, &t.boards_faults);
  return boards;
}

}  // namespace oneshot_calib::core
