#pragma once
/// A node class (constructed from a topic NodeHandle and a private NodeHandle) as a
/// nodelet: onInit constructs it with the nodelet's handles, so the standalone node
/// (src/nodes) and the nodelet run the same code. Callbacks come from the nodelet's
/// single-threaded queue, as with ros::spin() in the standalone node. A node that
/// cannot start logs NODELET_FATAL with the reason and the exception goes on to the
/// nodelet loader, which reports the load as failed.
#include <memory>
#include <string>

#include <nodelet/nodelet.h>

namespace oneshot_calib {

template <typename Node>
class NodeNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      node_ = std::make_unique<Node>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& e) {
      NODELET_FATAL("%s: %s", getName().c_str(), e.what());
      throw;
    }
  }

  std::unique_ptr<Node> node_;
};

}  // namespace oneshot_calib
