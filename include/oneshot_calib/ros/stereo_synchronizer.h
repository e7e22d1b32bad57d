#pragma once
/// Pairs a left and a right stream of stamped messages with message_filters, as
/// stereo_image_proc does: exact time (the same header stamp, the default) or
/// approximate time (the closest stamps, for cameras not triggered together). The
/// two-input case of CameraSynchronizer (camera_synchronizer.h), which also keeps the
/// pairs across a jump back in time (a looped bag, a restarted driver or simulation).
#include <functional>
#include <utility>
#include <vector>

#include "oneshot_calib/geometry/camera_id.h"
#include "oneshot_calib/ros/camera_synchronizer.h"

namespace oneshot_calib {

template <typename M>
class StereoSynchronizer {
 public:
  using ConstPtr = boost::shared_ptr<const M>;
  using PairCallback = std::function<void(const ConstPtr& left, const ConstPtr& right)>;
  /// A message dropped without a partner (exact time only; approximate time drops
  /// silently): the message and its camera.
  using DropCallback = std::function<void(const ConstPtr& msg, core::CameraId camera)>;

  /// left, right: message_filters inputs (e.g. message_filters::Subscriber,
  /// image_transport::SubscriberFilter), which must outlive this object.
  /// Throws core::InvalidInputError if queue_size < 1 or max_interval_s < 0.
  template <class LeftInput, class RightInput>
  StereoSynchronizer(LeftInput& left, RightInput& right, const StereoSyncOptions& options, PairCallback on_pair,
                     DropCallback on_drop)
      : sync_(
            2, options,
            [on_pair = std::move(on_pair)](const std::vector<ConstPtr>& msgs) { on_pair(msgs[0], msgs[1]); },
            [on_drop = std::move(on_drop)](const ConstPtr& msg, int input) {
              on_drop(msg, input == 0 ? core::CameraId::kLeft : core::CameraId::kRight);
            }) {
    sync_.connect(left, 0);
    sync_.connect(right, 1);
  }

  /// Times a side's stamps jumped back so far.
  int timeJumps() const { return sync_.timeJumps(); }

 private:
  CameraSynchronizer<M> sync_;
};

}  // namespace oneshot_calib
