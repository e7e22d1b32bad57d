#include "synthetic_frames.h"

#include "oneshot_calib/core/scene_layout.h"
#include "oneshot_calib/core/scene_renderer.h"

namespace oneshot_calib::tools {

std::vector<core::Board> trueBoards(const core::GroundTruth& truth, int camera) {
  std::vector<core::Board> boards;
  for (size_t b = 0; b < truth.scene.boards.size(); ++b) {
    const core::BoardTarget& target = truth.scene.boards[b];
    core::Board board;
    board.id = static_cast<int>(b);
    board.rows = target.rows;
    board.cols = target.cols;
    bool inside = true;
    for (const core::ProjectedCorner& corner : truth.corners[b][static_cast<size_t>(camera)]) {
      inside = inside && corner.in_image;
      board.corners_px.emplace_back(corner.uv_px.x(), corner.uv_px.y());
    }
    if (inside) boards.push_back(std::move(board));
  }
  return boards;
}

std::vector<SyntheticFrame> renderStereoFrames(const ImagingCondition& condition, std::uint64_t seed) {
  core::LayoutOptions layout;
  layout.seed = seed;
  layout.max_roll_deg = condition.max_roll_deg;
  core::RenderOptions render;
  render.seed = seed;
  render.blur_sigma_px = condition.blur_sigma_px;
  render.noise_sigma = condition.noise_sigma;
  render.gain = condition.gain;
  const core::Scene scene = core::makeKittiLikeScene(layout);
  const core::GroundTruth truth = core::makeGroundTruth(scene, render);
  std::vector<SyntheticFrame> frames;
  for (int camera : {core::kLeftCamera, core::kRightCamera}) {
    SyntheticFrame frame;
    frame.seed = seed;
    frame.camera = camera;
    frame.image = core::renderView(scene, camera, render);
    frame.truth = trueBoards(truth, camera);
    frames.push_back(std::move(frame));
  }
  return frames;
}

}  // namespace oneshot_calib::tools
