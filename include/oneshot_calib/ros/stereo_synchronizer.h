#pragma once
/// Pairs a left and a right stream of stamped messages with message_filters, as
/// stereo_image_proc does: exact time (the same header stamp, the default) or
/// approximate time (the closest stamps, for cameras not triggered together).
///
/// Time that jumps back (a looped bag, a restarted driver or simulation) starts a new
/// epoch: a side whose stamp is older than its previous one feeds a fresh synchronizer
/// from then on, while the other side keeps feeding the old one until it jumps too, so
/// that the last pairs before the jump and the first after it are all made (one
/// message_filters synchronizer would take the new stamps for stale and drop them).
#include <algorithm>
#include <array>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

#include <boost/shared_ptr.hpp>
#include <message_filters/pass_through.h>
#include <message_filters/sync_policies/approximate_time.h>
#include <message_filters/sync_policies/exact_time.h>
#include <message_filters/synchronizer.h>
#include <ros/time.h>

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
      : options_(options), on_pair_(std::move(on_pair)), on_drop_(std::move(on_drop)) {
    if (options.queue_size < 1) {
      throw core::InvalidInputError("~queue_size must be >= 1, not " + std::to_string(options.queue_size));
    }
    if (!(options.max_interval_s >= 0.0)) {
      throw core::InvalidInputError("~max_interval_s must be >= 0, not " + std::to_string(options.max_interval_s));
    }
    epochs_.push_back(std::make_unique<Epoch>(*this));
    left_connection_ = left.registerCallback(
        boost::function<void(const ConstPtr&)>([this](const ConstPtr& msg) { add(msg, core::CameraId::kLeft); }));
    right_connection_ = right.registerCallback(
        boost::function<void(const ConstPtr&)>([this](const ConstPtr& msg) { add(msg, core::CameraId::kRight); }));
  }
  ~StereoSynchronizer() {
    left_connection_.disconnect();
    right_connection_.disconnect();
  }
  StereoSynchronizer(const StereoSynchronizer&) = delete;
  StereoSynchronizer& operator=(const StereoSynchronizer&) = delete;

  /// Times a side's stamps jumped back so far.
  int timeJumps() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return jumps_;
  }

 private:
  using ExactPolicy = message_filters::sync_policies::ExactTime<M, M>;
  using ApproximatePolicy = message_filters::sync_policies::ApproximateTime<M, M>;
  using Exact = message_filters::Synchronizer<ExactPolicy>;
  using Approximate = message_filters::Synchronizer<ApproximatePolicy>;

  /// One message_filters synchronizer and the pass-throughs feeding it.
  struct Epoch {
    explicit Epoch(StereoSynchronizer& owner) {
      const auto queue = static_cast<uint32_t>(owner.options_.queue_size);
      if (owner.options_.approximate_sync) {
        ApproximatePolicy policy(queue);
        if (owner.options_.max_interval_s > 0.0)
          policy.setMaxIntervalDuration(ros::Duration(owner.options_.max_interval_s));
        approximate = std::make_unique<Approximate>(std::as_const(policy), inputs[0], inputs[1]);
        approximate->registerCallback(&StereoSynchronizer::onPair, &owner);
      } else {
        exact = std::make_unique<Exact>(ExactPolicy(queue), inputs[0], inputs[1]);
        exact->registerCallback(&StereoSynchronizer::onPair, &owner);
        exact->registerDropCallback(&StereoSynchronizer::onDrop, &owner);
      }
    }
    std::array<message_filters::PassThrough<M>, 2> inputs;  ///< left, right
    std::unique_ptr<Exact> exact;
    std::unique_ptr<Approximate> approximate;
  };

  /// Feeds msg to the epoch of its side, starting a new one when its stamp is older
  /// than the side's previous; drops the oldest epoch once both sides have left it (at
  /// most two epochs are kept).
  void add(const ConstPtr& msg, core::CameraId camera) {
    std::lock_guard<std::mutex> lock(mutex_);
    const int side = camera == core::CameraId::kLeft ? 0 : 1;
    const ros::Time stamp = msg->header.stamp;
    if (last_stamp_[side] && stamp < *last_stamp_[side]) {
      ++epoch_of_[side];
      ++jumps_;
      if (epoch_of_[side] >= static_cast<int>(epochs_.size())) epochs_.push_back(std::make_unique<Epoch>(*this));
      while (epochs_.size() > 2) {  // a side jumped twice while the other did not: the other joins the older
        epochs_.pop_front();
        for (int& epoch : epoch_of_) epoch = std::max(0, epoch - 1);
      }
    }
    last_stamp_[side] = stamp;
    epochs_[epoch_of_[side]]->inputs[side].add(msg);
    while (epoch_of_[0] > 0 && epoch_of_[1] > 0) {
      epochs_.pop_front();
      --epoch_of_[0];
      --epoch_of_[1];
    }
  }

  void onPair(const ConstPtr& left, const ConstPtr& right) { on_pair_(left, right); }
  void onDrop(const ConstPtr& left, const ConstPtr& right) {
    if (left) on_drop_(left, core::CameraId::kLeft);
    if (right) on_drop_(right, core::CameraId::kRight);
  }

  const StereoSyncOptions options_;
  PairCallback on_pair_;
  DropCallback on_drop_;
  mutable std::mutex mutex_;                        ///< guards what follows; held while pairs are signalled
  std::deque<std::unique_ptr<Epoch>> epochs_;       ///< the oldest first
  std::array<int, 2> epoch_of_{0, 0};               ///< per side, its epoch's index in epochs_
  std::array<std::optional<ros::Time>, 2> last_stamp_;  ///< per side, the stamp of its last message
  int jumps_ = 0;
  message_filters::Connection left_connection_, right_connection_;
};

}  // namespace oneshot_calib
