#pragma once
/// Pairs a left and a right stream of stamped messages with message_filters, as
/// stereo_image_proc does: exact time (the same header stamp, the default) or
/// approximate time (the closest stamps, for cameras not triggered together).
#include <functional>
#include <memory>
#include <string>
#include <utility>

#include <boost/shared_ptr.hpp>
#include <message_filters/sync_policies/approximate_time.h>
#include <message_filters/sync_policies/exact_time.h>
#include <message_filters/synchronizer.h>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/geometry/camera_id.h"
#include "oneshot_calib/ros/node_options.h"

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
      : on_pair_(std::move(on_pair)), on_drop_(std::move(on_drop)) {
    if (options.queue_size < 1) {
      throw core::InvalidInputError("~queue_size must be >= 1, not " + std::to_string(options.queue_size));
    }
    if (!(options.max_interval_s >= 0.0)) {
      throw core::InvalidInputError("~max_interval_s must be >= 0, not " + std::to_string(options.max_interval_s));
    }
    const auto queue = static_cast<uint32_t>(options.queue_size);
    if (options.approximate_sync) {
      ApproximatePolicy policy(queue);
      if (options.max_interval_s > 0.0) policy.setMaxIntervalDuration(ros::Duration(options.max_interval_s));
      approximate_ = std::make_unique<Approximate>(std::as_const(policy), left, right);
      approximate_->registerCallback(&StereoSynchronizer::onPair, this);
    } else {
      exact_ = std::make_unique<Exact>(ExactPolicy(queue), left, right);
      exact_->registerCallback(&StereoSynchronizer::onPair, this);
      exact_->registerDropCallback(&StereoSynchronizer::onDrop, this);
    }
  }

 private:
  using ExactPolicy = message_filters::sync_policies::ExactTime<M, M>;
  using ApproximatePolicy = message_filters::sync_policies::ApproximateTime<M, M>;
  using Exact = message_filters::Synchronizer<ExactPolicy>;
  using Approximate = message_filters::Synchronizer<ApproximatePolicy>;

  void onPair(const ConstPtr& left, const ConstPtr& right) { on_pair_(left, right); }
  void onDrop(const ConstPtr& left, const ConstPtr& right) {
    if (left) on_drop_(left, core::CameraId::kLeft);
    if (right) on_drop_(right, core::CameraId::kRight);
  }

  PairCallback on_pair_;
  DropCallback on_drop_;
  std::unique_ptr<Exact> exact_;
  std::unique_ptr<Approximate> approximate_;
};

}  // namespace oneshot_calib
