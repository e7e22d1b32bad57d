#pragma once
/// Groups N streams of stamped messages (one per camera, 2 to kMaxSynchronizedInputs)
/// with message_filters, as stereo_image_proc pairs two: exact time (the same header
/// stamp, the default) or approximate time (the closest stamps, for cameras not
/// triggered together). StereoSynchronizer (stereo_synchronizer.h) is the case N = 2.
///
/// Time that jumps back (a looped bag, a restarted driver or simulation) starts a new
/// epoch: an input whose stamp is older than its previous one feeds a fresh
/// synchronizer from then on, while the others keep feeding the old one until they jump
/// too, so that the last groups before the jump and the first after it are all made
/// (one message_filters synchronizer would take the new stamps for stale and drop them).
#include <algorithm>
#include <array>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <boost/shared_ptr.hpp>
#include <message_filters/connection.h>
#include <message_filters/pass_through.h>
#include <message_filters/sync_policies/approximate_time.h>
#include <message_filters/sync_policies/exact_time.h>
#include <message_filters/synchronizer.h>
#include <ros/time.h>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/ros/node_options.h"

namespace oneshot_calib {

/// Most inputs a CameraSynchronizer groups (KITTI's four cameras).
constexpr int kMaxSynchronizedInputs = 4;

template <typename M>
class CameraSynchronizer {
 public:
  using ConstPtr = boost::shared_ptr<const M>;
  /// One message per input, in input order, of one stamp (exact) or close stamps.
  using GroupCallback = std::function<void(const std::vector<ConstPtr>& msgs)>;
  /// A message dropped without partners (exact time only; approximate time drops
  /// silently): the message and its input.
  using DropCallback = std::function<void(const ConstPtr& msg, int input)>;

  /// Throws core::InvalidInputError if inputs is outside [2, kMaxSynchronizedInputs],
  /// queue_size < 1 or max_interval_s < 0. Feed it with connect or add.
  CameraSynchronizer(int inputs, const StereoSyncOptions& options, GroupCallback on_group, DropCallback on_drop)
      : options_(options),
        on_group_(std::move(on_group)),
        on_drop_(std::move(on_drop)),
        epoch_of_(inputs, 0),
        last_stamp_(inputs) {
    if (inputs < 2 || inputs > kMaxSynchronizedInputs) {
      throw core::InvalidInputError("synchronizing " + std::to_string(inputs) + " inputs: 2 to " +
                                    std::to_string(kMaxSynchronizedInputs) + " are supported");
    }
    if (options.queue_size < 1) {
      throw core::InvalidInputError("~queue_size must be >= 1, not " + std::to_string(options.queue_size));
    }
    if (!(options.max_interval_s >= 0.0)) {
      throw core::InvalidInputError("~max_interval_s must be >= 0, not " + std::to_string(options.max_interval_s));
    }
    epochs_.push_back(makeEpoch());
  }
  ~CameraSynchronizer() {
    for (message_filters::Connection& connection : connections_) connection.disconnect();
  }
  CameraSynchronizer(const CameraSynchronizer&) = delete;
  CameraSynchronizer& operator=(const CameraSynchronizer&) = delete;

  /// Feeds input `index` from a message_filters input (e.g. message_filters::Subscriber,
  /// image_transport::SubscriberFilter), which must outlive this object.
  template <class Input>
  void connect(Input& input, int index) {
    connections_.push_back(input.registerCallback(
        boost::function<void(const ConstPtr&)>([this, index](const ConstPtr& msg) { add(msg, index); })));
  }

  /// Feeds msg to the epoch of its input, starting a new one when its stamp is older
  /// than the input's previous; drops the oldest epoch once every input has left it (at
  /// most two epochs are kept).
  void add(const ConstPtr& msg, int input) {
    std::lock_guard<std::mutex> lock(mutex_);
    const ros::Time stamp = msg->header.stamp;
    if (last_stamp_[input] && stamp < *last_stamp_[input]) {
      ++epoch_of_[input];
      ++jumps_;
      if (epoch_of_[input] >= static_cast<int>(epochs_.size())) epochs_.push_back(makeEpoch());
      while (epochs_.size() > 2) {  // an input jumped twice while another did not: that one joins the older
        epochs_.pop_front();
        for (int& epoch : epoch_of_) epoch = std::max(0, epoch - 1);
      }
    }
    last_stamp_[input] = stamp;
    epochs_[epoch_of_[input]]->add(msg, input);
    while (*std::min_element(epoch_of_.begin(), epoch_of_.end()) > 0) {
      epochs_.pop_front();
      for (int& epoch : epoch_of_) --epoch;
    }
  }

  int inputs() const { return static_cast<int>(epoch_of_.size()); }

  /// Times an input's stamps jumped back so far.
  int timeJumps() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return jumps_;
  }

 private:
  /// One message_filters synchronizer and the pass-throughs feeding it.
  struct Epoch {
    virtual ~Epoch() = default;
    virtual void add(const ConstPtr& msg, int input) = 0;
  };

  /// message_filters signals nine arguments, those past the inputs null messages.
  template <std::size_t>
  using Argument = const ConstPtr&;
  template <std::size_t>
  using NullArgument = const boost::shared_ptr<const message_filters::NullType>&;
  template <typename Indices, typename NullIndices>
  struct SignalOf;
  template <std::size_t... I, std::size_t... J>
  struct SignalOf<std::index_sequence<I...>, std::index_sequence<J...>> {
    using Function = boost::function<void(Argument<I>..., NullArgument<J>...)>;
  };

  template <typename Indices>
  struct EpochOf;
  /// The epoch of sizeof...(I) inputs: message_filters' policies take the inputs'
  /// types as template arguments.
  template <std::size_t... I>
  struct EpochOf<std::index_sequence<I...>> : Epoch {
    template <std::size_t>
    using Message = M;
    using ExactPolicy = message_filters::sync_policies::ExactTime<Message<I>...>;
    using ApproximatePolicy = message_filters::sync_policies::ApproximateTime<Message<I>...>;
    using Signal = typename SignalOf<std::index_sequence<I...>, std::make_index_sequence<9 - sizeof...(I)>>::Function;

    explicit EpochOf(CameraSynchronizer& owner) {
      const auto queue = static_cast<uint32_t>(owner.options_.queue_size);
      const Signal on_group([&owner](const auto&... msgs) { owner.onGroup(msgs...); });
      if (owner.options_.approximate_sync) {
        ApproximatePolicy policy(queue);
        if (owner.options_.max_interval_s > 0.0)
          policy.setMaxIntervalDuration(ros::Duration(owner.options_.max_interval_s));
        approximate = std::make_unique<message_filters::Synchronizer<ApproximatePolicy>>(std::as_const(policy),
                                                                                          inputs[I]...);
        approximate->registerCallback(on_group);
      } else {
        exact = std::make_unique<message_filters::Synchronizer<ExactPolicy>>(ExactPolicy(queue), inputs[I]...);
        exact->registerCallback(on_group);
        exact->registerDropCallback(Signal([&owner](const auto&... msgs) { owner.onDrop(msgs...); }));
      }
    }
    void add(const ConstPtr& msg, int input) override { inputs[input].add(msg); }

    std::array<message_filters::PassThrough<M>, sizeof...(I)> inputs;
    std::unique_ptr<message_filters::Synchronizer<ExactPolicy>> exact;
    std::unique_ptr<message_filters::Synchronizer<ApproximatePolicy>> approximate;
  };

  std::unique_ptr<Epoch> makeEpoch() {
    switch (inputs()) {
      case 2: return std::make_unique<EpochOf<std::make_index_sequence<2>>>(*this);
      case 3: return std::make_unique<EpochOf<std::make_index_sequence<3>>>(*this);
      default: return std::make_unique<EpochOf<std::make_index_sequence<4>>>(*this);
    }
  }

  /// The messages of the signal's arguments, in input order (the null ones skipped).
  static void collect(std::vector<ConstPtr>* msgs, const ConstPtr& msg) { msgs->push_back(msg); }
  template <typename Null>
  static void collect(std::vector<ConstPtr>*, const Null&) {}

  template <typename... Args>
  void onGroup(const Args&... args) {
    std::vector<ConstPtr> msgs;
    (collect(&msgs, args), ...);
    on_group_(msgs);
  }
  template <typename... Args>
  void onDrop(const Args&... args) {
    std::vector<ConstPtr> msgs;
    (collect(&msgs, args), ...);
    for (size_t input = 0; input < msgs.size(); ++input)
      if (msgs[input]) on_drop_(msgs[input], static_cast<int>(input));
  }

  const StereoSyncOptions options_;
  GroupCallback on_group_;
  DropCallback on_drop_;
  mutable std::mutex mutex_;                             ///< guards what follows; held while groups are signalled
  std::deque<std::unique_ptr<Epoch>> epochs_;            ///< the oldest first
  std::vector<int> epoch_of_;                            ///< per input, its epoch's index in epochs_
  std::vector<std::optional<ros::Time>> last_stamp_;     ///< per input, the stamp of its last message
  int jumps_ = 0;
  std::vector<message_filters::Connection> connections_;
};

}  // namespace oneshot_calib
